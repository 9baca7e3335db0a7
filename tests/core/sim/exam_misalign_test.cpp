// The emulator's subject with misaligned carriers (ExamConfig::misalign_deg), its static
// calibration trial (examStaticTrial) and its pointer pivoting in a divot (ExamConfig::pointer).
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "core/calibration/calibration.h"
#include "core/calibration/pivot.h"
#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"
#include "core/measure/calibrated.h"
#include "core/measure/pipeline.h"
#include "core/sim/exam_model.h"

using namespace romscope;

namespace {

CarrierObservation observation(const SimFrame& f, int c) {
  const auto cc = static_cast<std::size_t>(c);
  CarrierObservation o;
  o.count = f.carrier_count[cc];
  for (std::size_t k = 0; k < static_cast<std::size_t>(o.count); ++k) {
    o.visible[k] = f.carrier_visible[cc][k];
    o.position_mm[k] = f.carrier_markers[cc][k];
  }
  return o;
}

// Largest error of the calibrated angles against the truth over the exam (every 5th frame).
double calibratedError(const ExamConfig& cfg, double skin_error_mm, double* misalignment_error) {
  const ExamStaticTrial st = examStaticTrial(cfg, 2.0, skin_error_mm);
  CalibrationInput in{st.marker_set, st.trial, "static", {}};
  const Calibration cal = calibrate(in);
  const JointPreset preset = jointPreset(cfg.joint, cfg.side);
  const CalibratedJoint cj = calibratedJoint(cal, preset, true);
  ExamSimulator sim(cfg);
  *misalignment_error =
      std::max(std::abs(cj.proximal->misalignment_deg - sim.misalignmentDeg(kProximalCarrier)),
               std::abs(cj.distal->misalignment_deg - sim.misalignmentDeg(kDistalCarrier)));
  MeasurementPipeline pipeline(cj.config);
  SimFrame f;
  double worst = 0;
  long n = 0;
  while (sim.next(&f)) {
    if (f.frame % 5 != 0) continue;
    const CarrierObservation d = observation(f, kDistalCarrier);
    const CarrierObservation p = observation(f, kProximalCarrier);
    const AngleFrame a = pipeline.process(d, &p, f.frame, f.time_s);
    if (!a.valid) continue;
    ++n;
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(a.clinical_deg[k] - f.truth_clinical_deg[k]));
  }
  CHECK(n > 50);
  return worst;
}

}  // namespace

TEST_CASE("misaligned carriers: turned 0.5–1.5× misalign_deg off the anatomy; the truth stays") {
  ExamConfig aligned;
  aligned.seed = 3;
  ExamConfig turned = aligned;
  turned.misalign_deg = 25;
  turned.misalign_seed = 7;
  ExamSimulator a(aligned), b(turned);
  for (int c : {kProximalCarrier, kDistalCarrier}) {
    CHECK(a.misalignmentDeg(c) == doctest::Approx(0).epsilon(1e-9));
    CHECK(b.misalignmentDeg(c) >= 12.5 - 1e-9);
    CHECK(b.misalignmentDeg(c) <= 37.5 + 1e-9);
  }
  SimFrame fa, fb;
  double moved = 0;
  while (a.next(&fa) && b.next(&fb)) {
    CHECK((fa.truth_rotation - fb.truth_rotation).norm() < 1e-12);
    for (int c : {kProximalCarrier, kDistalCarrier}) {
      const auto cc = static_cast<std::size_t>(c);
      const Eigen::Vector3d m1 =
          (c == kProximalCarrier ? turned.proximal : turned.distal).markers_mm[0];
      // marker 1 sits where it did; the carrier turns by its mounting
      CHECK((fa.carrier_rotation[cc] * m1 + fa.carrier_translation[cc] -
             fb.carrier_rotation[cc] * m1 - fb.carrier_translation[cc])
                .norm() < 1e-9);
      moved =
          std::max(moved, rotationAngleBetween(fa.carrier_rotation[cc], fb.carrier_rotation[cc]) *
                              kDegPerRad);
    }
  }
  CHECK(moved > 12);
  // the mounting depends on misalign_seed alone, not on the exam's seed (rounds of the emulator)
  ExamConfig other = turned;
  other.seed = 99;
  CHECK((ExamSimulator(other).mounting(kDistalCarrier) - b.mounting(kDistalCarrier)).norm() <
        1e-12);
}

TEST_CASE("examStaticTrial calibrates the emulator's subject: angles between anatomical frames") {
  for (const auto& joint_side :
       {std::pair{Joint::Elbow, Side::Right}, std::pair{Joint::Knee, Side::Left}}) {
    // copies: clang 14 cannot capture structured bindings (CAPTURE is a lambda)
    const Joint joint = joint_side.first;
    const Side side = joint_side.second;
    CAPTURE(jointName(joint));
    ExamConfig cfg;
    cfg.joint = joint;
    cfg.side = side;
    cfg.misalign_deg = 25;
    cfg.misalign_seed = 4;
    cfg.occlusion = false;
    double mis = 0;
    // exact landmarks: the calibration recovers the mounting; only marker noise remains
    CHECK(calibratedError(cfg, 0.0, &mis) < 1.0);
    CHECK(mis < 0.5);
    // 2 mm palpation error on every landmark: a few degrees at most
    CHECK(calibratedError(cfg, 2.0, &mis) < 5.0);
  }
  // the static trial's marker set names the segments and every landmark the frames need
  ExamConfig cfg;
  const ExamStaticTrial st = examStaticTrial(cfg, 1.0);
  REQUIRE(st.marker_set.carriers.size() == 2);
  CHECK(st.marker_set.carriers[0].segment == Segment::Humerus);
  CHECK(st.marker_set.carriers[1].segment == Segment::Forearm);
  CHECK(st.marker_set.landmarks.count("EL_R") == 1);
  CHECK(st.trial.frameCount() == 60);
  CHECK(st.trial.markerCount() == 8 + st.marker_set.landmarks.size());
}

TEST_CASE("the examiner's pointer pivots in its divot: pivot RMS < 0.3 mm, tip within 0.5 mm") {
  ExamConfig cfg;
  cfg.pointer = ExamConfig::defaultPointer();
  cfg.pointer_tip_mm = Eigen::Vector3d(2, -3, 1);  // anywhere in the definition's coordinates
  cfg.misalign_deg = 25;
  ExamSimulator sim(cfg);
  SimFrame f;
  std::vector<PoseSample> poses;
  while (sim.next(&f) && f.time_s < 15.0) {
    const auto p = static_cast<std::size_t>(kPointerCarrier);
    REQUIRE(f.carrier_count[p] == 5);
    // the true tip stays in the divot
    CHECK((f.carrier_rotation[p] * cfg.pointer_tip_mm + f.carrier_translation[p] -
           cfg.pointer_divot_mm)
              .norm() < 1e-9);
    std::vector<Eigen::Vector3d> model, measured;
    for (std::size_t k = 0; k < 5; ++k) {
      model.push_back(cfg.pointer->markers_mm[k]);
      measured.push_back(f.carrier_markers[p][k]);
    }
    const RigidFit fit = fitRigidClosedForm(model, measured, {}, false);
    poses.push_back({fit.R, fit.t});
  }
  const PivotResult r = solvePivot(poses);
  MESSAGE("pivot RMS " << r.rms_mm << " mm, tip error " << (r.tip_mm - cfg.pointer_tip_mm).norm()
                       << " mm, rotation " << r.rotation_deg << "°, " << r.frames << " frames");
  CHECK(r.rms_mm < 0.3);
  CHECK((r.tip_mm - cfg.pointer_tip_mm).norm() < 0.5);
  CHECK((r.pivot_mm - cfg.pointer_divot_mm).norm() < 0.5);
  CHECK(r.rotation_deg > 30);
}
