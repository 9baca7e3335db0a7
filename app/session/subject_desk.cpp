#include "app/session/subject_desk.h"

#include <cstdlib>
#include <exception>
#include <filesystem>

#include "core/io/carrier_json.h"
#include "core/io/utc_time.h"
#include "core/sign/store_key.h"
#include "render/report/exam_report.h"
#include "render/report/report_assembly.h"
#include "render/report/report_issue.h"

namespace romscope::app {

void SubjectDesk::say(std::string key, std::string detail) {
  message_key_ = std::move(key);
  message_detail_ = std::move(detail);
}

std::string SubjectDesk::message() const {
  return message_detail_.empty() ? message_key_ : message_key_ + " " + message_detail_;
}

bool SubjectDesk::open() {
  if (store_) return true;
  try {
    store_ = Store::open(resolveStoreLocation(db_option_));
    say("store:", store_->description());
    return true;
  } catch (const std::exception& e) {
    say("store error:", e.what());
    return false;
  }
}

bool SubjectDesk::find(const std::string& id) {
  if (!open()) return false;
  try {
    auto found = store_->subject(id);
    if (!found) {
      say("no such subject, create it:", id);
      return false;
    }
    if (!subject_ || subject_->id != found->id) newExam();
    subject_ = std::move(found);
    history_key_.reset();
    say("subject", id);
    return true;
  } catch (const std::exception& e) {
    say("store error:", e.what());
    return false;
  }
}

bool SubjectDesk::create(const SubjectRecord& subject) {
  if (!open()) return false;
  try {
    SubjectRecord s = subject;
    if (s.created_at.empty()) s.created_at = utcNowIso8601();
    store_->addSubject(s);
    return find(s.id);
  } catch (const std::exception& e) {
    say("store error:", e.what());
    return false;
  }
}

std::vector<SubjectRecord> SubjectDesk::subjects() {
  if (!store_) return {};
  try {
    return store_->subjects();
  } catch (const std::exception& e) {
    say("store error:", e.what());
    return {};
  }
}

void SubjectDesk::newExam() {
  exam_id_.reset();
  exam_side_.reset();
  exam_started_at_.clear();
}

bool SubjectDesk::save(const ExamSession& session, const SourceIdentity& device,
                       const std::string& examiner) {
  if (!subject_) {
    say("choose a subject first", "");
    return false;
  }
  if (session.measurements().empty()) {
    say("no trial yet: start and stop the exam first", "");
    return false;
  }
  if (!open()) return false;
  const ExamSettings& settings = session.settings();
  try {
    ExamRecord exam;
    if (exam_id_) {
      const auto saved = store_->exam(*exam_id_);
      if (!saved) throw StoreError("exam " + std::to_string(*exam_id_) + " is gone");
      exam = *saved;
    } else {
      exam.subject = subject_->id;
      exam.started_at = session.measurements().front().started_at;
      exam.examiner = examiner;
      exam.joint = settings.joint;
      exam.side = session.measurements().front().side;  // the injured side is measured first
      exam.protocol = protocol;
      exam.device = {device.model, device.serial, device.firmware};
      exam.software_version = ROMSCOPE_VERSION_STRING;
      exam.carriers_json = formatCarriersJson(settings.carriers);
    }
    if (exam.joint != settings.joint)
      throw StoreError("exam " + std::to_string(exam.id) + " is of the " +
                       std::string(jointName(exam.joint)) + ": start a new exam for the " +
                       std::string(jointName(settings.joint)));
    exam.measurements = session.measurements();
    exam.traces = session.traces();
    for (const Side side : {exam.side, otherSide(exam.side)})
      calibrationOf(exam, side) = session.trialCalibration(side).value_or(CalibrationUsed{});
    for (const auto& m : exam.measurements)
      if (m.side != exam.side) exam.protocol = Protocol::Bilateral;
    exam.ended_at = utcNowIso8601();
    if (exam_id_) {
      store_->updateExam(exam);
    } else {
      exam_id_ = store_->saveExam(exam);
      exam_side_ = exam.side;
    }
    history_key_.reset();
    say("exam saved:",
        std::to_string(*exam_id_) + " (" + std::to_string(exam.measurements.size()) + ")");
    return true;
  } catch (const std::exception& e) {
    say("store error:", e.what());
    return false;
  }
}

std::string SubjectDesk::reportDir() const {
  if (!report_dir.empty()) return report_dir;
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base = xdg && *xdg ? std::filesystem::path(xdg)
                                     : home      ? std::filesystem::path(home) / ".local/share"
                                                 : std::filesystem::temp_directory_path();
  return (base / "romscope" / "reports").string();
}

bool SubjectDesk::writeReport(bool chinese) {
  if (!exam_id_ || !open()) {
    say("save the exam first", "");
    return false;
  }
  try {
    report::ReportRequest request;
    request.exam_ids = {*exam_id_};
    request.lang = chinese ? Language::Chinese : Language::English;
    request.settings = report::loadReportSettings("");
    request.software_version = ROMSCOPE_VERSION_STRING;
    const report::ReportInput input = report::assembleReport(*store_, request);
    const std::filesystem::path dir = reportDir();
    std::filesystem::create_directories(dir);
    const std::filesystem::path path = dir / report::defaultReportName(request.exam_ids);
    const StoreLocation location = resolveStoreLocation(db_option_);
    const sign::SigningKey key =
        sign::SigningKey::storeKey(sign::storeKeyPath(location), sign::storeKeyName(location));
    report::issueReport(*store_, input, key, path.string());
    last_report_ = path.string();
    say("report written:", last_report_);
    return true;
  } catch (const std::exception& e) {
    say("report failed:", e.what());
    return false;
  }
}

const std::vector<HistoryPoint>& SubjectDesk::history(Joint joint, Side side, bool refresh) {
  const auto key = std::make_pair(joint, side);
  if (!subject_ || !open()) {
    history_.clear();
    return history_;
  }
  if (refresh || history_key_ != key) {
    try {
      history_ = store_->history(subject_->id, joint, side);
      history_key_ = key;
    } catch (const std::exception& e) {
      say("store error:", e.what());
      history_.clear();
    }
  }
  return history_;
}

}  // namespace romscope::app
