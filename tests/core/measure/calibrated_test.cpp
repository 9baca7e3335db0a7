// Anatomical calibration end to end on a synthetic subject whose carriers are strapped on 20–60°
// off the anatomy: calibrate from a static trial, then read a motion trial through the pipeline.
#include "core/measure/calibrated.h"

#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "core/calibration/calibration.h"
#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"
#include "core/sim/anatomical_subject.h"

using namespace romscope;

namespace {

CarrierObservation observe(const TrcData& trc, std::size_t f,
                           const std::vector<std::string>& labels) {
  CarrierObservation obs;
  obs.count = static_cast<int>(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto col = trc.findLabel(labels[i]);
    REQUIRE(col);
    obs.visible[i] = trc.present(f, *col);
    const double* p = trc.marker(f, *col);
    obs.position_mm[i] = {p[0], p[1], p[2]};
  }
  return obs;
}

double wrapDiff(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

// A motion away from gimbal lock, in the preset's raw angles.
Eigen::Vector3d motion(Joint joint, double t) {
  if (joint == Joint::Shoulder)
    return {-60 + 30 * std::sin(1.3 * t), 70 + 25 * std::sin(0.9 * t), 20 * std::cos(1.1 * t)};
  return {50 * std::sin(1.3 * t), 15 * std::sin(0.7 * t + 1), 25 * std::cos(1.1 * t)};
}

struct Errors {
  double max_deg = 0, rms_deg = 0;
  int frames = 0, valid = 0;
};

// The subject's CAST calibration from its static trial, as `romscope calibrate` makes it.
Calibration calibrationOf(const AnatomicalSubject& subject) {
  CalibrationInput in;
  in.marker_set = subject.markerSet();
  in.static_trial = subject.staticTrial(2.0);
  in.static_source = "static.trc";
  return calibrate(in);
}

Errors runSubject(Joint joint, Side side, double noise_rms3d_mm, std::uint32_t seed,
                  bool anatomical_zero = true) {
  AnatomicalSubjectConfig sc;
  sc.joint = joint;
  sc.side = side;
  sc.noise = MarkerNoiseSpec{noise_rms3d_mm};
  sc.seed = seed;
  const AnatomicalSubject subject(sc);
  const Calibration cal = calibrationOf(subject);
  REQUIRE(cal.segments.size() == 2);
  if (noise_rms3d_mm == 0) {
    CHECK(cal.segments[0].misalignment_deg ==
          doctest::Approx(subject.misalignmentDeg(0)).epsilon(1e-6));
    CHECK(cal.segments[1].misalignment_deg ==
          doctest::Approx(subject.misalignmentDeg(1)).epsilon(1e-6));
  }
  const CalibratedJoint cj = calibratedJoint(cal, subject.preset(), anatomical_zero);
  MeasurementPipeline pipeline(cj.config);
  const SubjectTrial trial = subject.motionTrial(4.0, [&](double t) { return motion(joint, t); });
  Errors e;
  double sq = 0;
  for (std::size_t f = 0; f < trial.data.frameCount(); ++f) {
    const auto d = observe(trial.data, f, cj.distal_labels);
    const auto p = observe(trial.data, f, cj.proximal_labels);
    const AngleFrame a = pipeline.process(d, &p);
    ++e.frames;
    if (!a.valid) continue;
    ++e.valid;
    for (int k = 0; k < 3; ++k) {
      const double err = wrapDiff(a.raw_deg[k], trial.truth_raw_deg[f][k]);
      e.max_deg = std::max(e.max_deg, err);
      sq += err * err;
    }
  }
  e.rms_deg = std::sqrt(sq / std::max(1, 3 * e.valid));
  return e;
}

}  // namespace

TEST_CASE(
    "calibrated ISB angles equal the truth for every joint and side, carriers 20-60 deg off") {
  for (Joint joint : allJoints())
    for (Side side : {Side::Right, Side::Left}) {
      CAPTURE(jointName(joint));
      CAPTURE(sideName(side));
      const Errors e = runSubject(joint, side, 0.0, 11 + static_cast<unsigned>(joint));
      CHECK(e.valid == e.frames);
      CHECK(e.max_deg < 0.01);
    }
}

TEST_CASE("with 0.3 mm marker noise the calibrated angles stay within 1 deg RMS") {
  for (Joint joint : allJoints())
    for (Side side : {Side::Right, Side::Left}) {
      CAPTURE(jointName(joint));
      CAPTURE(sideName(side));
      const Errors e =
          runSubject(joint, side, 0.3, 40 + static_cast<unsigned>(joint));
      CHECK(e.valid == e.frames);
      CHECK(e.rms_deg < 1.0);
    }
}

TEST_CASE("a calibration of the other side names the segment it lacks") {
  AnatomicalSubjectConfig sc;
  sc.joint = Joint::Elbow;
  sc.side = Side::Right;
  sc.seed = 5;
  const Calibration cal = calibrationOf(AnatomicalSubject(sc));
  CHECK_FALSE(missingSegment(cal, jointPreset(Joint::Elbow, Side::Right)));
  const auto missing = missingSegment(cal, jointPreset(Joint::Elbow, Side::Left));
  REQUIRE(missing);
  CHECK(missing->segment == Segment::Humerus);
  REQUIRE(missing->side);
  CHECK(*missing->side == Side::Left);
  const auto knee = missingSegment(cal, jointPreset(Joint::Knee, Side::Right));
  REQUIRE(knee);
  CHECK(knee->segment == Segment::Femur);  // the proximal segment first
  CHECK(knee->side == Side::Right);
  const auto neck = missingSegment(cal, jointPreset(Joint::Neck, Side::Right));
  REQUIRE(neck);
  CHECK_FALSE(neck->side);  // a midline segment has no side
  CHECK_THROWS_WITH_AS(calibratedJoint(cal, jointPreset(Joint::Elbow, Side::Left), true),
                       "the calibration has no left humerus, which the left elbow needs "
                       "(calibrate a carrier with \"segment\": \"humerus\")",
                       CalibrationError);
}
