// A recorded pointer session replayed through LiveCalibration: the emulator's examiner pivots the
// pointer, holds it on each landmark in the guided order, then moves the joint; the replay takes
// every landmark (not the pivot), records the movement and finds the carriers' true mounting.
#include "core/calibration/pointer_session.h"

#include <algorithm>

#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"
#include "core/sim/exam_model.h"

using namespace romscope;

namespace {

ExamConfig sessionConfig(Joint joint, Side side) {
  ExamConfig cfg;
  cfg.joint = joint;
  cfg.side = side;
  cfg.calibration_session = true;
  cfg.misalign_deg = 25;
  cfg.misalign_seed = 3;
  cfg.seed = 3;
  return cfg;
}

PointerDefinition examPointer(const ExamConfig& cfg) {
  PointerDefinition p;
  p.carrier = ExamConfig::defaultPointer();
  p.tip_mm = cfg.pointer_tip_mm;
  return p;
}

// The simulator's own labels (the replay's input once FrameObserver has labelled the strays).
std::vector<CarrierObservation> labelled(const SimFrame& f) {
  std::vector<CarrierObservation> obs(3);
  for (int c = 0; c < 3; ++c) {
    const auto k = static_cast<std::size_t>(c);
    obs[k].count = f.carrier_count[k];
    for (int i = 0; i < f.carrier_count[k]; ++i) {
      obs[k].position_mm[static_cast<std::size_t>(i)] =
          f.carrier_markers[k][static_cast<std::size_t>(i)];
      obs[k].visible[static_cast<std::size_t>(i)] =
          f.carrier_visible[k][static_cast<std::size_t>(i)];
    }
  }
  return obs;
}

// Replays the session's frames with time < until_s.
PointerSession replay(const ExamConfig& cfg, double until_s) {
  ExamSimulator sim(cfg);
  PointerSession session(examStaticTrial(cfg, 0.5).marker_set, examPointer(cfg), cfg.joint,
                         cfg.side);
  SimFrame f;
  while (sim.next(&f) && f.time_s < until_s) session.update(f.time_s, labelled(f));
  return session;
}

}  // namespace

TEST_CASE("pointer session: every landmark on its hold, the pivot skipped, the mounting found") {
  for (const auto& joint_side : {std::pair{Joint::Knee, Side::Right},
                                 {Joint::Elbow, Side::Left},
                                 {Joint::Hip, Side::Left},
                                 {Joint::Shoulder, Side::Right},
                                 {Joint::Ankle, Side::Right}}) {
    const Joint joint = joint_side.first;  // copies: clang 14 lambdas (CAPTURE)
    const Side side = joint_side.second;
    CAPTURE(jointName(joint));
    const ExamConfig cfg = sessionConfig(joint, side);
    const ExamSimulator sim(cfg);
    const CalibrationSchedule plan = sim.schedule();
    PointerSession session = replay(cfg, plan.exam.start_s);
    const Calibration cal = session.finish();
    const PointerSessionSummary& s = session.summary();
    REQUIRE(s.taken.size() == plan.holds.size());
    for (std::size_t i = 0; i < plan.holds.size(); ++i) {  // each taken during its own hold
      CHECK(s.taken[i].key == plan.holds[i].key);
      CHECK(s.taken[i].time_s > plan.holds[i].hold.start_s);
      CHECK(s.taken[i].time_s < plan.holds[i].hold.end_s());
    }
    CHECK(s.pivot_frames > 200);  // the 6 s pivot was seen and not taken for a hold
    // hip, shoulder: SCoRE; knee, elbow: SARA; ankle: no functional movement
    const bool ball = joint == Joint::Hip || joint == Joint::Shoulder;
    const bool functional = jointHasFunctional(joint);
    CHECK(s.functional == functional);
    if (functional) CHECK(s.functional_span_deg > 60);
    const auto uses = [&](const char* method) {
      return std::any_of(cal.methods.begin(), cal.methods.end(),
                         [&](const MethodRecord& m) { return m.method == method; });
    };
    CHECK(uses("score") == (functional && ball));
    CHECK(uses("sara") == (functional && !ball));
    REQUIRE(cal.segments.size() == 2);
    // the static pose: the carriers as they stood when the last landmark was taken
    ExamSimulator at_last(cfg);
    SimFrame last;
    while (at_last.next(&last) && last.time_s < s.taken.back().time_s - 1e-9) {
    }
    for (int c = 0; c < 2; ++c) {
      const SegmentCalibration& seg = cal.segments[static_cast<std::size_t>(c)];
      const CarrierDefinition& def = c == 0 ? cfg.proximal : cfg.distal;
      const auto k = static_cast<std::size_t>(c);
      const Eigen::Matrix3d true_frame = last.carrier_rotation[k] * *carrierFrame(def.markers_mm);
      CHECK(rotationAngleBetween(seg.static_pose.R, true_frame) * kDegPerRad < 0.5);
      CHECK((seg.static_pose.o_mm -
             (last.carrier_rotation[k] * def.markers_mm[0] + last.carrier_translation[k]))
                .norm() < 1.0);
      // the anatomical frame in the carrier frame is the inverse of the carrier's mounting
      const double err =
          rotationAngleBetween(seg.anatomical.R, sim.mounting(c).transpose()) * kDegPerRad;
      MESSAGE(jointName(joint) << " " << seg.carrier << ": misalignment " << seg.misalignment_deg
                               << "° (truth " << sim.misalignmentDeg(c) << "°), frame error " << err
                               << "°");
      CHECK(err < 4.0);  // 2 mm palpation error on landmarks 40–400 mm apart
      CHECK(seg.misalignment_deg == doctest::Approx(sim.misalignmentDeg(c)).epsilon(0.2));
    }
  }
}

TEST_CASE("pointer session refusals: a landmark never held, no functional movement, no tip") {
  const ExamConfig cfg = sessionConfig(Joint::Knee, Side::Right);
  const CalibrationSchedule plan = ExamSimulator(cfg).schedule();
  REQUIRE(plan.holds.size() > 3);
  // cut before the third hold: the third landmark is named, and the two taken
  PointerSession cut = replay(cfg, plan.holds[2].hold.start_s);
  try {
    cut.finish();
    FAIL("expected a CalibrationError");
  } catch (const CalibrationError& e) {
    const std::string what = e.what();
    CHECK(what.find("landmark " + plan.holds[2].key) != std::string::npos);
    CHECK(what.find("never held") != std::string::npos);
    CHECK(what.find("taken: " + plan.holds[0].key + ", " + plan.holds[1].key) != std::string::npos);
  }
  // stopped before the functional movement: every landmark, but no motion to fit the axis to
  PointerSession still = replay(cfg, plan.functional.start_s);
  CHECK(still.summary().taken.size() == plan.holds.size());
  CHECK_THROWS_WITH_AS(still.finish(), doctest::Contains("no functional movement of the knee"),
                       CalibrationError);
  PointerDefinition no_tip = examPointer(cfg);
  no_tip.tip_mm.reset();
  CHECK_THROWS_WITH_AS(
      PointerSession(examStaticTrial(cfg, 0.5).marker_set, no_tip, cfg.joint, cfg.side),
      doctest::Contains("pivot"), CalibrationError);
  MarkerSet no_layout = examStaticTrial(cfg, 0.5).marker_set;
  no_layout.carriers[1].def.markers_mm.clear();
  CHECK_THROWS_WITH_AS(PointerSession(no_layout, examPointer(cfg), cfg.joint, cfg.side),
                       doctest::Contains("has no markers_mm"), CalibrationError);
  CHECK_THROWS_WITH_AS(PointerSession(examStaticTrial(cfg, 0.5).marker_set, examPointer(cfg),
                                      Joint::Hip, Side::Right),
                       doctest::Contains("no carrier on the pelvis"), CalibrationError);
}
