// romscope report: stored exams as a signed-off PDF (graded by CN-2016 or against AAOS), and
// romscope verify: whether a report still matches the store and the recordings.
#include <cstdio>
#include <stdexcept>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "app/guarded.h"
#include "core/io/input_error.h"
#include "core/io/sha256.h"
#include "core/records/store.h"
#include "render/report/exam_report.h"
#include "render/report/report_assembly.h"

namespace romscope::app {
namespace {

int reportCommand(const ReportOptions& o) {
  report::ReportRequest request;
  if (o.lang != "en" && o.lang != "zh")
    throw UsageError("--lang is en or zh (got \"" + o.lang + "\")");
  request.lang = o.lang == "zh" ? report::Lang::Zh : report::Lang::En;
  const auto standard = parseStandard(o.standard);
  if (!standard) throw UsageError("--standard is cn2016 or aaos (got \"" + o.standard + "\")");
  request.standard = *standard;
  request.settings = report::loadReportSettings(o.settings);
  request.software_version = ROMSCOPE_VERSION_STRING;
  for (const long long id : o.exam_ids) request.exam_ids.push_back(id);
  auto store = Store::open(resolveStoreLocation(o.db));
  report::ReportInput in;
  try {
    in = report::assembleReport(*store, request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  for (const report::ReportExam& x : in.exams)
    if (!x.cn2016 && !x.aaos)
      std::fprintf(stderr, "romscope report: exam %lld not graded: %s\n",
                   static_cast<long long>(x.exam.id), x.grade_error.c_str());
  report::writeExamReport(in, o.output);
  std::fprintf(stderr, "romscope report: %zu exam(s) → %s (%s, %s), data SHA-256 %s\n",
               in.exams.size(), o.output.c_str(), o.lang.c_str(),
               std::string(standardName(in.standard)).c_str(), in.data_sha256.c_str());
  return kExitOk;
}

bool recordingMatches(const RecordingRef& r) {
  std::string actual;
  try {
    actual = sha256File(r.path);
  } catch (const std::exception& e) {
    std::printf("recording %s: cannot be read (%s)\n", r.path.c_str(), e.what());
    return false;
  }
  const bool same = actual == r.sha256;
  std::printf("recording %s: %s\n", r.path.c_str(),
              same ? "matches" : ("CHANGED (SHA-256 now " + actual + ")").c_str());
  return same;
}

// Exit 0: the report matches; 1: it does not (or cannot be checked), with what differs.
int verifyCommand(const VerifyOptions& o) {
  const auto stamp = report::readStamp(o.pdf);
  if (!stamp)
    throw InputError(o.pdf, "has no romscope report stamp (not written by romscope report)");
  auto store = Store::open(resolveStoreLocation(o.db));
  bool ok = true;
  std::vector<ExamRecord> exams;
  for (const std::int64_t id : stamp->exam_ids) {
    const auto exam = store->exam(id);
    if (!exam) {
      std::printf("exam %lld: not in %s\n", static_cast<long long>(id),
                  store->description().c_str());
      ok = false;
      continue;
    }
    for (const RecordingRef& r : exam->recordings) ok = recordingMatches(r) && ok;
    exams.push_back(*exam);
  }
  if (exams.size() == stamp->exam_ids.size()) {
    const bool same = reportDataDigest(exams) == stamp->data_sha256;
    std::printf("exam data: %s\n",
                same ? "matches the report" : "CHANGED since the report was made");
    ok = ok && same;
  }
  const VerifyReport audit = store->verify();
  if (!audit.problems.empty()) {
    std::printf("store: %zu integrity problem(s), first: %s\n", audit.problems.size(),
                audit.problems.front().c_str());
    ok = false;
  }
  std::printf("%s: %s\n", o.pdf.c_str(), ok ? "VERIFIED" : "DOES NOT MATCH");
  return ok ? kExitOk : kExitData;
}

}  // namespace

int runReport(const ReportOptions& o) {
  return guarded("report", reportCommand, o);
}
int runVerify(const VerifyOptions& o) {
  return guarded("verify", verifyCommand, o);
}

}  // namespace romscope::app
