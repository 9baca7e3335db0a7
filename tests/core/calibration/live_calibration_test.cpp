// Calibration with a pointer, live: a synthetic subject stands still while the pointer's tip is
// held on each landmark, then a functional movement; the result reads the motion like the truth.
#include "core/calibration/live_calibration.h"

#include <cmath>
#include <random>

#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/calibration/trial_poses.h"
#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/measure/calibrated.h"
#include "core/sim/anatomical_subject.h"

using namespace romscope;

namespace {

PointerDefinition pointer() {
  PointerDefinition p;
  p.carrier = {"pointer", {{0, 0, 0}, {60, 0, 0}, {10, 45, 0}, {30, 20, 25}}};
  p.tip_mm = Eigen::Vector3d(20, -140, 5);
  return p;
}

std::vector<std::vector<std::optional<PoseSample>>> posesOf(const TrcData& trc,
                                                            const MarkerSet& set) {
  std::vector<std::vector<std::optional<PoseSample>>> out(
      trc.frameCount(), std::vector<std::optional<PoseSample>>(set.carriers.size()));
  for (std::size_t c = 0; c < set.carriers.size(); ++c) {
    const auto cols = carrierColumns(trc, set.carriers[c], "trial");
    const auto poses = carrierPoses(trc, cols, set.carriers[c].def, 0, trc.frameCount());
    for (std::size_t f = 0; f < poses.size(); ++f)
      if (poses[f]) out[f][c] = poses[f]->pose;
  }
  return out;
}

// Holds the tip on every landmark of the static trial (error_mm off, in a random direction).
void digitiseAll(LiveCalibration& live, const AnatomicalSubject& subject, const TrcData& st,
                 double error_mm, double& t) {
  const auto poses = posesOf(st, subject.markerSet());
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  const PointerDefinition ptr = pointer();
  const Eigen::Matrix3d R = expSO3(Eigen::Vector3d(0.4, -0.9, 0.3));
  std::size_t f = 0;
  for (const auto& [key, label] : subject.markerSet().landmarks) {
    const auto col = st.findLabel(label);
    REQUIRE(col);
    const Eigen::Vector3d off = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * error_mm;
    live.arm(key);
    // the pointer is lifted off the last landmark first (as an examiner does)
    live.update(t, poses[f], PoseSample{R, Eigen::Vector3d(0, 0, 50) - R * *ptr.tip_mm});
    t += 1.0 / 60;
    for (int k = 0; k < 40 && live.armed(); ++k, f = (f + 1) % st.frameCount(), t += 1.0 / 60) {
      const double* p = st.marker(f, *col);
      const Eigen::Vector3d target = Eigen::Vector3d(p[0], p[1], p[2]) + off;
      live.update(t, poses[f], PoseSample{R, target - R * *ptr.tip_mm});
    }
    CHECK_FALSE(live.armed());  // digitised after 0.5 s still
  }
}

double worstError(const Calibration& cal, const AnatomicalSubject& subject) {
  const CalibratedJoint cj = calibratedJoint(cal, subject.preset(), true);
  MeasurementPipeline pipeline(cj.config);
  const SubjectTrial trial = subject.motionTrial(3.0, [](double t) {
    return Eigen::Vector3d(40 * std::sin(1.3 * t), 10 * std::sin(0.7 * t), 15 * std::cos(t));
  });
  double worst = 0;
  for (std::size_t f = 0; f < trial.data.frameCount(); ++f) {
    const auto observe = [&](const std::vector<std::string>& labels) {
      CarrierObservation obs;
      obs.count = static_cast<int>(labels.size());
      for (std::size_t i = 0; i < labels.size(); ++i) {
        const double* x = trial.data.marker(f, *trial.data.findLabel(labels[i]));
        obs.position_mm[i] = {x[0], x[1], x[2]};
        obs.visible[i] = true;
      }
      return obs;
    };
    const CarrierObservation d = observe(cj.distal_labels), p = observe(cj.proximal_labels);
    const AngleFrame a = pipeline.process(d, &p);
    REQUIRE(a.valid);
    worst = std::max(worst, (a.raw_deg - trial.truth_raw_deg[f]).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE(
    "live pointer calibration: exact landmarks give the true angles; 2 mm errors stay small") {
  AnatomicalSubjectConfig sc;
  sc.layouts_in_marker_set = true;  // live: the carriers' layouts are known
  sc.joint = Joint::Knee;
  sc.side = Side::Left;
  const AnatomicalSubject subject(sc);
  const TrcData st = subject.staticTrial(2.0);
  double t = 0;
  LiveCalibration exact(subject.markerSet(), pointer());
  digitiseAll(exact, subject, st, 0.0, t);
  const Calibration cal = exact.compute();
  CHECK(cal.segments.size() == 2);
  CHECK(cal.segments[0].misalignment_deg ==
        doctest::Approx(subject.misalignmentDeg(0)).epsilon(1e-6));
  CHECK(worstError(cal, subject) < 0.01);

  LiveCalibration skin(subject.markerSet(), pointer());
  digitiseAll(skin, subject, st, 2.0, t);
  const double worst = worstError(skin.compute(), subject);
  MESSAGE("knee, landmarks digitised 2 mm off: worst raw-angle error " << worst << "°");
  CHECK(worst > 0.01);  // the error shows …
  CHECK(worst < 5.0);   // … but a 2 mm palpation error moves the axes by a few degrees at most
}

TEST_CASE("live calibration: a moving tip restarts the hold; a pointer without a tip is refused") {
  PointerDefinition no_tip = pointer();
  no_tip.tip_mm.reset();
  AnatomicalSubjectConfig sc;
  sc.layouts_in_marker_set = true;  // live: the carriers' layouts are known
  const AnatomicalSubject subject(sc);
  CHECK_THROWS_AS(LiveCalibration(subject.markerSet(), no_tip), CalibrationError);
  LiveCalibration live(subject.markerSet(), pointer());
  live.arm("LE_R");
  for (int k = 0; k < 60; ++k)  // the tip drifts 2 mm a frame: never still
    live.update(k / 60.0, {},
                PoseSample{Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0 * k, 0, 0)});
  CHECK(live.armed());
  CHECK(live.landmarks().empty());
  CHECK_THROWS_AS(live.arm("XX_R"), CalibrationError);
  // nothing digitised: computing names what is missing
  CHECK_THROWS_WITH_AS(live.compute(), doctest::Contains("missing landmark"), CalibrationError);
}

TEST_CASE("live calibration: a functional hip recording gives the hip centre by SCoRE") {
  AnatomicalSubjectConfig sc;
  sc.layouts_in_marker_set = true;  // live: the carriers' layouts are known
  sc.joint = Joint::Hip;
  sc.landmark_joint_centres = false;  // no HJC landmark: the functional trial must find it
  const AnatomicalSubject subject(sc);
  const TrcData st = subject.staticTrial(2.0);
  double t = 0;
  LiveCalibration live(subject.markerSet(), pointer());
  digitiseAll(live, subject, st, 0.0, t);
  const TrcData fn = subject.functionalTrial(20.0, 50.0).data;
  const auto poses = posesOf(fn, subject.markerSet());
  live.startFunctional(Joint::Hip, Side::Right);
  for (std::size_t f = 0; f < poses.size(); ++f, t += 1.0 / 60)
    live.update(t, poses[f], std::nullopt);
  CHECK(live.functionalSpanDeg() > 40);
  live.stopFunctional();
  const Calibration cal = live.compute();
  bool score = false;
  for (const auto& m : cal.methods) score = score || (m.item == "HJC_R" && m.method == "score");
  CHECK(score);
  CHECK(worstError(cal, subject) < 0.01);
}
