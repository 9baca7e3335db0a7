#include "render/report/report_assembly.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/error/error.h"
#include "core/grading/exam_grading.h"
#include "core/io/input_error.h"
#include "core/io/utc_time.h"
#include "render/report/report_method.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

ReportSettings parseSettings(const std::string& text, const std::string& source) {
  const json j = json::parse(text, nullptr, false);
  if (!j.is_object()) throw InputError(source, "is not a JSON object");
  ReportSettings s;
  const std::pair<const char*, std::string*> fields[] = {{"institution", &s.institution},
                                                         {"department", &s.department},
                                                         {"address", &s.address},
                                                         {"examiner", &s.examiner},
                                                         {"reviewer", &s.reviewer}};
  for (const auto& item : j.items()) {
    std::string* field = nullptr;
    for (const auto& f : fields)
      if (item.key() == f.first) field = f.second;
    if (!field)
      throw InputError(source, "unknown field \"" + item.key() +
                                   "\" (institution, department, address, examiner, reviewer)");
    if (!item.value().is_string())
      throw InputError(source, "\"" + item.key() + "\" must be a string");
    *field = item.value().get<std::string>();
  }
  return s;
}

// Why an exam cannot be graded, in Chinese (the grading core words it in English): each side's
// directions without a passive trial, or a joint the standard does not grade.
std::string gradeErrorZh(const ExamRecord& exam, Standard standard) {
  const std::string id = std::to_string(exam.id);
  const std::vector<std::string> graded = gradedDirections(exam.joint);
  if (standard == Standard::Cn2016 && graded.empty())
    return "检查 " + id + " 为" + jointLabel(Language::Chinese, exam.joint) +
           "，本标准不评定（仅评定肩、肘、腕、髋、膝、踝关节）";
  std::string out;
  for (const Side side : {exam.side, otherSide(exam.side)}) {
    const auto measured = [&](const std::string& direction, bool passive) {
      return std::any_of(exam.measurements.begin(), exam.measurements.end(), [&](const auto& m) {
        return m.side == side && m.direction == direction &&
               (!passive || m.mode == ExamMode::Passive);
      });
    };
    bool any = false;
    std::string missing;
    for (const std::string& d : graded) {
      any = any || measured(d, false);
      if (!measured(d, true))
        missing += (missing.empty() ? "" : "、") + directionLabel(Language::Chinese, exam.joint, d);
    }
    if (side != exam.side && (!any || exam.protocol != Protocol::Bilateral)) continue;
    if (!missing.empty())
      out += (out.empty() ? "" : "；") + sideJointLabel(Language::Chinese, side, exam.joint) +
             "缺少被动测量：" + missing;
  }
  if (out.empty()) out = "所需的被动测量不完整";
  return "检查 " + id + "：" + out + "（romscope measure --exam " + id + " --passive）";
}

ReportExam gradedExam(const ExamRecord& exam, Standard standard, Language lang) {
  ReportExam x;
  x.exam = exam;
  try {
    const GradeRequest request = gradeRequestFromExam(exam, standard);
    if (standard == Standard::Cn2016)
      x.cn2016 = gradeCn2016(request);
    else
      x.aaos = gradeAaos(request);
  } catch (const GradeError& e) {  // the report still shows what was measured, and why not
    x.grade_error = lang == Language::Chinese ? gradeErrorZh(exam, standard) : e.what();
  }
  x.method = methodLines(exam, lang == Language::Chinese);
  // methodLines ends with CN-2016's grading method: an AAOS report states its own
  if (standard == Standard::Aaos && !x.method.empty()) x.method.back() = aaosLabels(lang).method;
  return x;
}

}  // namespace

ReportSettings loadReportSettings(const std::string& path_option) {
  fs::path path = path_option;
  if (path.empty()) {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    const fs::path base = xdg && *xdg ? fs::path(xdg) : home ? fs::path(home) / ".config" : "";
    if (base.empty()) return {};
    path = base / "romscope" / "report.json";
    if (!fs::exists(path)) return {};
  }
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSettings(ss.str(), path.string());
}

ReportInput assembleReport(Store& store, const ReportRequest& request) {
  if (request.exam_ids.empty()) throw UsageError("no exam to report");
  std::vector<ExamRecord> exams;
  for (const std::int64_t id : request.exam_ids) {
    for (const ExamRecord& e : exams)
      if (e.id == id) throw UsageError("exam " + std::to_string(id) + " is given twice");
    const auto exam = store.exam(id);
    if (!exam)
      throw StoreError("no exam " + std::to_string(id) + " in " + store.description() +
                       " (romscope exam list shows them)");
    if (!exams.empty() && exam->subject != exams.front().subject)
      throw UsageError("exam " + std::to_string(id) + " is of subject \"" + exam->subject +
                       "\", exam " + std::to_string(exams.front().id) + " of \"" +
                       exams.front().subject + "\": a report is of one subject");
    exams.push_back(*exam);
  }
  ReportInput in;
  in.lang = request.lang;
  in.standard = request.standard;
  in.settings = request.settings;
  if (const auto subject = store.subject(exams.front().subject)) in.subject = *subject;
  in.subject.id = exams.front().subject;
  for (const ExamRecord& exam : exams)
    in.exams.push_back(gradedExam(exam, request.standard, request.lang));
  in.generated_at = utcNowIso8601();
  in.software_version = request.software_version;
  in.data_sha256 = reportDataDigest(exams);
  in.measurement_sha256 = reportMeasurementDigest(exams);
  return in;
}

std::string defaultReportName(const std::vector<std::int64_t>& exam_ids) {
  std::string name = "exam";
  for (const std::int64_t id : exam_ids) name += "-" + std::to_string(id);
  return name + ".pdf";
}

}  // namespace romscope::report
