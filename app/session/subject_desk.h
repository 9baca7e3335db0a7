#pragma once
// The visualiser's side of the subject/exam store (the Subject and History panels' model): the
// store opened on first use, the subject being examined, the exam being built from the session's
// trials (saved new, then updated as trials and the other side are added) and the subject's
// history. No ImGui here, so tests drive it like the panels do.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/exam_session.h"
#include "app/session/live_grading.h"
#include "core/acquisition/acquisition.h"
#include "core/records/store.h"

namespace romscope::app {

class SubjectDesk {
 public:
  explicit SubjectDesk(std::string db_option = "") : db_option_(std::move(db_option)) {}

  // Opens the store if it is not open; false with message() when it cannot be.
  bool open();
  // The last outcome: a fixed English phrase (translated by the panel) and its data (an ID, the
  // store, an error text), and both together.
  const std::string& messageKey() const { return message_key_; }
  const std::string& messageDetail() const { return message_detail_; }
  std::string message() const;
  std::string storeDescription() const { return store_ ? store_->description() : ""; }

  // The subject: found by ID, or created. false with message() (unknown, exists, bad field).
  bool find(const std::string& id);
  bool create(const SubjectRecord& subject);
  const std::optional<SubjectRecord>& subject() const { return subject_; }
  std::vector<SubjectRecord> subjects();  // for the picker; empty when the store is closed

  // The exam being built. The protocol and the injured side are fixed at the first save.
  Protocol protocol = Protocol::Unilateral;
  std::optional<std::int64_t> examId() const { return exam_id_; }
  std::optional<Side> examSide() const { return exam_side_; }
  // Saves the session's trials as the exam (a new one, or the one saved before updated).
  bool save(const ExamSession& session, const SourceIdentity& device, const std::string& examiner);
  void newExam();  // the next save starts a new exam
  // The saved exam as a PDF report (render/report, as `romscope report`), in the reports folder
  // ($XDG_DATA_HOME/romscope/reports, or reportDir()) as exam-ID.pdf; the path in message().
  bool writeReport(bool chinese);
  std::string reportDir() const;
  std::string report_dir;  // empty: the default above
  const std::string& lastReport() const { return last_report_; }

  // The session's trials graded as they would be saved (the panel's grading line).
  LiveGrader grader;

  // The subject's best ROM per direction and session for joint/side (cached until refresh).
  const std::vector<HistoryPoint>& history(Joint joint, Side side, bool refresh = false);

 private:
  std::string db_option_;
  std::unique_ptr<Store> store_;
  void say(std::string key, std::string detail);
  std::string message_key_, message_detail_;
  std::optional<SubjectRecord> subject_;
  std::optional<std::int64_t> exam_id_;
  std::optional<Side> exam_side_;
  std::string exam_started_at_;
  std::string last_report_;
  std::vector<HistoryPoint> history_;
  std::optional<std::pair<Joint, Side>> history_key_;
};

}  // namespace romscope::app
