// The Calibration panel's workflow without a window: pivot the pointer, digitise the joint's
// landmarks in the guided order, compute; the calibration finds the carriers' true misalignment.
#include "app/session/calibration_workflow.h"

#include <doctest/doctest.h>

#include "app/session/exam_session.h"
#include "app/session/scripted_exam.h"
#include "core/calibration/trial_poses.h"
#include "core/geometry/rotation.h"
#include "core/sim/anatomical_subject.h"

using namespace romscope;
using namespace romscope::app;

namespace {

PointerDefinition pointerWithoutTip() {
  PointerDefinition p;
  p.carrier = {"pointer", {{0, 0, 0}, {110, 0, 0}, {20, 90, 0}, {60, 40, 45}, {90, 70, 20}}};
  return p;
}
const Eigen::Vector3d kTip(40, 30, -150);

}  // namespace

TEST_CASE("calibration workflow: pivot, guided landmarks, compute") {
  AnatomicalSubjectConfig sc;
  sc.joint = Joint::Ankle;  // tibia and foot: every landmark is palpable (no hip centre)
  sc.layouts_in_marker_set = true;
  const AnatomicalSubject subject(sc);
  const MarkerSet& set = subject.markerSet();
  CalibrationWorkflow w;
  w.begin(Joint::Ankle, Side::Right, set.carriers[0].def, set.carriers[1].def, pointerWithoutTip());
  CHECK(w.live() == nullptr);  // no tip yet
  std::string error;
  CHECK_FALSE(w.compute(&error));
  CHECK(error.find("pivot") != std::string::npos);

  // pivot: the tip rests at a divot while the pointer turns about two axes
  w.startPivot();
  const Eigen::Vector3d divot(100, -50, -1300);
  double t = 0;
  for (int k = 0; k < 240; ++k, t += 1.0 / 60) {
    const Eigen::Matrix3d R =
        expSO3(Eigen::Vector3d(0.35 * std::sin(0.11 * k), 0.3 * std::cos(0.07 * k), 0.1));
    w.update(t, std::nullopt, std::nullopt, PoseSample{R, divot - R * kTip});
  }
  const std::string line = w.finishPivot();
  CHECK(line.find("pivot RMS") != std::string::npos);
  REQUIRE(w.live());
  CHECK((*w.pointer()->tip_mm - kTip).norm() < 1e-6);

  // the guided order arms each missing landmark in turn; the tip is held on each for 0.6 s
  const TrcData st = subject.staticTrial(2.0);
  std::vector<std::vector<std::optional<PoseSample>>> poses(2);
  for (std::size_t c = 0; c < 2; ++c)
    for (const auto& p : carrierPoses(st, carrierColumns(st, set.carriers[c], "static"),
                                      set.carriers[c].def, 0, st.frameCount()))
      poses[c].push_back(p ? std::optional<PoseSample>(p->pose) : std::nullopt);
  const Eigen::Matrix3d R = expSO3(Eigen::Vector3d(0.2, 0.5, -0.3));
  std::size_t f = 0;
  for (const auto& key : w.landmarks()) {
    // the pointer is lifted off the last landmark first (as an examiner does)
    w.update(t, poses[0][f % st.frameCount()], poses[1][f % st.frameCount()],
             PoseSample{R, Eigen::Vector3d(0, 0, 50) - R * kTip});
    t += 1.0 / 60;
    REQUIRE(w.live()->armed());
    CHECK(*w.live()->armed() == key);
    const auto col = st.findLabel(set.landmarks.at(key));
    REQUIRE(col);
    for (int k = 0; k < 40 && w.live()->armed() && *w.live()->armed() == key;
         ++k, ++f, t += 1.0 / 60) {
      f %= st.frameCount();
      const double* p = st.marker(f, *col);
      w.update(t, poses[0][f], poses[1][f],
               PoseSample{R, Eigen::Vector3d(p[0], p[1], p[2]) - R * kTip});
    }
    CHECK(w.live()->landmarks().count(key) == 1);
  }
  CHECK_FALSE(w.live()->armed());  // all taken
  const auto cal = w.compute(&error);
  REQUIRE(cal);
  REQUIRE(cal->segments.size() == 2);
  CHECK(cal->segments[0].misalignment_deg ==
        doctest::Approx(subject.misalignmentDeg(0)).epsilon(1e-6));
  CHECK(cal->segments[1].misalignment_deg ==
        doctest::Approx(subject.misalignmentDeg(1)).epsilon(1e-6));
}

// End to end through the visualiser's model: the built-in emulator's examiner pivots the
// pointer, touches the landmarks (2 mm off), moves the joint, then examines it; the session
// follows the timetable, computes the calibration, and reads the exam against the truth.
TEST_CASE("the exam session follows the emulator's examiner and then reads anatomical angles") {
  for (const auto& joint_side : {std::pair{Joint::Knee, Side::Right}, {Joint::Elbow, Side::Left}}) {
    // copies: clang 14 cannot capture structured bindings (CAPTURE is a lambda)
    const Joint joint = joint_side.first;
    const Side side = joint_side.second;
    CAPTURE(jointName(joint));
    ExamConfig exam;
    exam.joint = joint;
    exam.side = side;
    exam.calibration_session = true;
    exam.misalign_deg = 25;
    exam.misalign_seed = 3;
    ExamSimulator sim(exam);
    const CalibrationSchedule plan = sim.schedule();
    ExamSettings es = defaultExamSettings();
    es.joint = joint;
    es.side = side;
    es.carriers = {exam.proximal, exam.distal};
    es.pointer = PointerDefinition{ExamConfig::defaultPointer(), std::nullopt, std::nullopt};
    ExamSession session(es);
    SimFrame f;
    bool calibrated = false;
    std::string message;
    double worst = 0;
    int compared = 0;
    while (sim.next(&f)) {
      session.process(trackerFrameFromSim(f, static_cast<std::int64_t>(f.time_s * 1e9)));
      if (!calibrated) {
        if (auto cal = session.workflow().follow(plan, session.timeS(), &message)) {
          ExamSettings e = session.settings();
          e.calibration = std::make_shared<const Calibration>(std::move(*cal));
          session.apply(e);
          REQUIRE(session.calibrated());
          calibrated = true;
        }
        continue;
      }
      if (f.phase != SessionPhase::Exam || !session.last().valid) continue;
      worst = std::max(worst,
                       (session.last().clinical_deg - f.truth_clinical_deg).cwiseAbs().maxCoeff());
      ++compared;
    }
    CAPTURE(message);
    REQUIRE(calibrated);
    CHECK(session.workflow().live()->landmarks().size() == session.workflow().landmarks().size());
    CHECK(compared > 100);
    MESSAGE(jointName(joint) << ": worst clinical-angle error in the exam " << worst << "°");
    CHECK(worst < 5.0);
  }
}
