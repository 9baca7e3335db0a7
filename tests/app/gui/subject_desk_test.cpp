// The Subject panel's model: a subject created in the store, the session's trials saved as an
// exam, the other side added to the same exam, the subject's history read back, and the exam's
// PDF report written.
#include "app/session/subject_desk.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <unistd.h>

#include <climits>
#include <doctest/doctest.h>

#include "app/session/exam_session.h"
#include "app/session/scripted_exam.h"
#include "core/calibration/calibration.h"
#include "core/calibration/calibration_file.h"
#include "core/io/sha256.h"
#include "core/sign/pdf_signature.h"
#include "core/sim/exam_model.h"
#include "render/report/exam_report.h"

using namespace romscope;
using namespace romscope::app;

namespace {

std::string scratchDb() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("romscope_desk_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return (dir / "romscope.db").string();
}

void trial(ExamSession* session, ScriptedExam* script, double from_s, double to_s) {
  session->captureNeutral();
  script->feedUntil(from_s, session);
  REQUIRE(session->neutralState() == NeutralState::Ready);
  session->startExam();
  script->feedUntil(to_s, session);
  session->stopExam();
}

}  // namespace

TEST_CASE("the Subject panel saves both sides of a bilateral exam and reads the history") {
  const std::string db = scratchDb();
  SubjectDesk desk(db);
  CHECK_FALSE(desk.find("S-1"));  // not there yet
  SubjectRecord subject;
  subject.id = "S-1";
  subject.sex = 'M';
  REQUIRE_MESSAGE(desk.create(subject), desk.message());
  REQUIRE(desk.subject());
  CHECK(desk.subject()->sex == 'M');
  CHECK_FALSE(desk.create(subject));  // the ID exists
  CHECK(desk.message().find("S-1") != std::string::npos);

  ExamSession session;
  CHECK_FALSE(desk.save(session, {}, "tester"));  // no trial yet
  ExamConfig right;
  right.seed = 3;
  ScriptedExam script_right(right);
  trial(&session, &script_right, 2.1, 14.0);
  desk.protocol = Protocol::Bilateral;
  REQUIRE_MESSAGE(desk.save(session, {"Polaris Vega", "P9-1", "007"}, "tester"), desk.message());
  REQUIRE(desk.examId());
  const std::int64_t id = *desk.examId();

  ExamSettings left = session.settings();
  left.side = Side::Left;
  session.apply(left);
  ExamConfig left_exam = right;
  left_exam.side = Side::Left;
  ScriptedExam script_left(left_exam);
  trial(&session, &script_left, 2.1, 14.0);
  REQUIRE(desk.save(session, {"Polaris Vega", "P9-1", "007"}, "tester"));
  CHECK(*desk.examId() == id);  // the same exam, updated

  const auto store = Store::open(resolveStoreLocation(db));
  const auto exam = store->exam(id);
  REQUIRE(exam);
  CHECK(exam->protocol == Protocol::Bilateral);
  CHECK(exam->side == Side::Right);
  CHECK(exam->device.serial == "P9-1");
  CHECK(exam->examiner == "tester");
  REQUIRE(exam->measurements.size() == 8);
  int left_count = 0;
  for (const auto& m : exam->measurements) left_count += m.side == Side::Left;
  CHECK(left_count == 4);
  CHECK(exam->measurements[0].rom_deg == doctest::Approx(135).epsilon(0.03));
  // each side's trial kept its angle–time trace, reaching the flexion the table reports
  REQUIRE(exam->traces.size() == 2);
  CHECK(exam->traces[0].side == Side::Right);
  CHECK(exam->traces[1].side == Side::Left);
  CHECK(traceCovers(exam->traces[0], exam->measurements[0]));
  std::int32_t peak = INT32_MIN;
  for (const TraceBucket& b : exam->traces[0].buckets) peak = std::max(peak, b.hi_cdeg[0]);
  CHECK(peak == std::lround(exam->measurements[0].max_deg * 100));
  CHECK(store->verify().ok);

  const auto& history = desk.history(Joint::Elbow, Side::Left, true);
  REQUIRE_FALSE(history.empty());
  CHECK(history.front().exam == id);

  // the Report button: the saved exam as a PDF in the reports folder, stamped with its ID
  desk.report_dir = (std::filesystem::path(db).parent_path() / "reports").string();
  REQUIRE_MESSAGE(desk.writeReport(true), desk.message());
  CHECK(desk.lastReport() == desk.report_dir + "/exam-" + std::to_string(id) + ".pdf");
  const auto stamp = report::readStamp(desk.lastReport());
  REQUIRE(stamp);
  CHECK(stamp->exam_ids == std::vector<std::int64_t>{id});
  CHECK(stamp->data_sha256 == reportDataDigest({*exam}));
  CHECK(desk.message().find(desk.lastReport()) != std::string::npos);
  {  // signed with the store's key and recorded as issued, as `romscope report` does
    std::ifstream in(desk.lastReport(), std::ios::binary);
    const std::string pdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto signatures = sign::findPdfSignatures(pdf);
    REQUIRE(signatures.size() == 1);
    CHECK(signatures.front().digest_valid);
    CHECK(signatures.front().whole_file);
    auto reader = Store::open(resolveStoreLocation(db), "", Store::Access::ReadOnly);
    const auto issued = reader->issuedReport(sha256Hex(pdf));
    REQUIRE(issued);
    CHECK(issued->exam_ids == std::vector<std::int64_t>{id});
    CHECK(issued->signer_sha256 == signatures.front().signer_fingerprint);
  }

  desk.newExam();
  CHECK_FALSE(desk.examId());
  CHECK_FALSE(desk.writeReport(false));  // nothing saved in this exam yet
}

namespace {

// The emulator subject's CAST calibration of one elbow (its static trial, as `romscope calibrate`).
std::shared_ptr<const Calibration> elbowCalibration(const ExamConfig& exam) {
  const ExamStaticTrial t = examStaticTrial(exam);
  CalibrationInput input;
  input.marker_set = t.marker_set;
  input.static_trial = t.trial;
  input.static_source = "static.trc";
  return std::make_shared<const Calibration>(calibrate(input));
}

ExamSettings calibratedElbow(Side side, std::shared_ptr<const Calibration> calibration) {
  ExamSettings s = defaultExamSettings();
  s.joint = Joint::Elbow;
  s.side = side;
  s.calibration = std::move(calibration);
  return s;
}

}  // namespace

TEST_CASE("each side of a bilateral exam keeps the calibration its trials were measured with") {
  const std::string db = scratchDb();
  SubjectDesk desk(db);
  SubjectRecord subject;
  subject.id = "S-CAL";
  REQUIRE(desk.create(subject));
  desk.protocol = Protocol::Bilateral;

  ExamConfig right;
  right.seed = 3;
  right.misalign_deg = 20;
  ExamConfig left = right;
  left.side = Side::Left;
  const auto right_cal = elbowCalibration(right), left_cal = elbowCalibration(left);

  ExamSession session(calibratedElbow(Side::Right, right_cal));
  REQUIRE_MESSAGE(session.calibrated(), session.calibrationMessage());
  ScriptedExam script_right(right);
  trial(&session, &script_right, 2.1, 14.0);
  session.apply(calibratedElbow(Side::Left, left_cal));
  REQUIRE(session.calibrated());
  ScriptedExam script_left(left);
  trial(&session, &script_left, 2.1, 14.0);
  // both sides measured before the first save: the injured side is the one measured first
  REQUIRE_MESSAGE(desk.save(session, {"Polaris Vega", "P9-1", "007"}, "tester"), desk.message());

  const auto store = Store::open(resolveStoreLocation(db));
  const auto exam = store->exam(*desk.examId());
  REQUIRE(exam);
  CHECK(exam->side == Side::Right);
  CHECK(exam->protocol == Protocol::Bilateral);
  const CalibrationUsed right_used = calibrationUsed(formatCalibrationJson(*right_cal));
  const CalibrationUsed left_used = calibrationUsed(formatCalibrationJson(*left_cal));
  REQUIRE(right_used.sha256 != left_used.sha256);
  CHECK(exam->calibration == right_used);
  CHECK(exam->other_side_calibration == left_used);
  CHECK(store->verify().ok);

  // the left side again, now without its calibration (the right side's does not apply to it):
  // the trial is refused, saying why, and nothing is added
  session.apply(calibratedElbow(Side::Left, right_cal));
  CHECK_FALSE(session.calibrated());
  session.captureNeutral();
  script_left.feedUntil(script_left.time() + 2.1, &session);
  REQUIRE(session.neutralState() == NeutralState::Ready);
  const std::size_t trials = session.measurements().size();
  session.startExam();
  CHECK_FALSE(session.examRunning());
  CHECK(session.trialRefusal().find("the left side's trials so far were measured with "
                                    "calibration " +
                                    left_used.sha256.substr(0, 16)) != std::string::npos);
  session.stopExam();
  CHECK(session.measurements().size() == trials);
  // with its own calibration again it runs
  session.apply(calibratedElbow(Side::Left, left_cal));
  trial(&session, &script_left, script_left.time() + 0.5, script_left.time() + 8.0);
  CHECK(session.trialRefusal().empty());
  CHECK(session.measurements().size() > trials);
}
