#include "core/measure/accuracy_trial.h"

#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "core/calibration/functional.h"
#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/measure/pipeline.h"
#include "core/tracking/marker_noise.h"

namespace romscope::accuracy {
namespace {

constexpr double kLeverMm = 100;          // carrier centroid to the protractor's hinge
constexpr double kLandmarkSpanMm = 80;    // two digitised points on the hinge (≈ epicondyles)
constexpr double kLandmarkArmMm = 60;     // the third point, on the protractor's arm
constexpr double kFunctionalArcDeg = 90;  // the functional trial: one slow 0→90° flexion
constexpr double kFunctionalSeconds = 3;

double wrap180(double deg) {
  return deg - 360.0 * std::round(deg / 360.0);
}

double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

// Unit part of v perpendicular to the unit vector n.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return (v - v.dot(n) * n).normalized();
}

// The right-handed frame whose column `axis` is along dir and whose next column leans to hint.
Eigen::Matrix3d alignedFrame(int axis, const Eigen::Vector3d& dir, const Eigen::Vector3d& hint) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  Eigen::Matrix3d A;
  A.col(axis) = dir.normalized();
  A.col(b) = perpendicular(hint, A.col(axis));
  A.col(c) = A.col(axis).cross(A.col(b));
  return A;
}

struct Scene {
  std::vector<Eigen::Vector3d> model;  // markers relative to marker 1, carrier frame
  Eigen::Matrix3d C0;                  // carrier axes at neutral, tracker coordinates
  Eigen::Vector3d origin;              // marker 1 at neutral
  Eigen::Vector3d axis;                // the protractor's axis, carrier frame (unit)
  Eigen::Vector3d arm;                 // hinge → carrier direction ⊥ axis, carrier frame
  Eigen::Vector3d pivot;               // a point on the protractor's axis, tracker coordinates

  std::vector<Eigen::Vector3d> markersAt(double deg) const {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(deg * kRadPerDeg, C0 * axis).matrix();
    std::vector<Eigen::Vector3d> out;
    for (const auto& m : model) out.push_back(pivot + R * (origin + C0 * m - pivot));
    return out;
  }
};

Scene makeScene(const AccuracyConfig& cfg, const TrialSpec& spec, std::mt19937& rng) {
  Scene s;
  const Eigen::Matrix3d F = *carrierFrame(cfg.phantom.markers_mm);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& m : cfg.phantom.markers_mm) {
    s.model.push_back(F.transpose() * (m - cfg.phantom.markers_mm[0]));
    centroid += s.model.back() / static_cast<double>(cfg.phantom.markers_mm.size());
  }
  // the protractor stands in the Polaris Spectra volume, tilted toward the camera
  s.C0 = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix();
  s.origin = Eigen::Vector3d(30, -60, -1400);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double phi = (spec.random_offset ? u01(rng) : 1.0) * spec.offset_deg * kRadPerDeg;
  const double psi = 2.0 * kPi * u01(rng);
  const int b = (spec.axis + 1) % 3, c = (spec.axis + 2) % 3;
  const Eigen::Vector3d tilt_about =
      std::cos(psi) * Eigen::Vector3d::Unit(b) + std::sin(psi) * Eigen::Vector3d::Unit(c);
  s.axis = Eigen::AngleAxisd(phi, tilt_about) * Eigen::Vector3d::Unit(spec.axis);
  s.arm = perpendicular(Eigen::Vector3d::Unit(b), s.axis);
  // the hinge sits kLeverMm from the carrier's centroid, as on a protractor arm or a limb
  s.pivot = s.origin + s.C0 * (centroid - kLeverMm * s.arm);
  return s;
}

std::vector<CarrierObservation> captureWindow(const Scene& s, double deg, int frames,
                                              MarkerNoise& noise) {
  noise.startWindow();
  const auto truth = s.markersAt(deg);
  std::vector<CarrierObservation> out(static_cast<std::size_t>(frames));
  for (auto& o : out) noise.observe(truth, &o);
  return out;
}

PipelineConfig pipelineConfig(const AccuracyConfig& cfg) {
  PipelineConfig pc;
  pc.sequence = *parseEulerSequence("ZYX");
  pc.distal = cfg.phantom;
  pc.solver = cfg.solver;
  pc.marker_sigma_mm = MarkerNoiseSpec{cfg.noise.frameRms3dMm()}.perAxisSdMm();
  return pc;
}

// Pointer landmarks: two points on the hinge axis and one toward the carrier, each with the
// pointer's error, put into the carrier frame by the measured neutral pose C0m.
Eigen::Matrix3d landmarkFrame(const AccuracyConfig& cfg, const Scene& s, int axis,
                              const Eigen::Matrix3d& C0m, std::mt19937& rng) {
  std::normal_distribution<double> err(0.0, MarkerNoiseSpec{cfg.pointer_rms3d_mm}.perAxisSdMm());
  const auto digitise = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p + Eigen::Vector3d(err(rng), err(rng), err(rng)));
  };
  const Eigen::Vector3d n = s.C0 * s.axis, arm = s.C0 * s.arm;
  const Eigen::Vector3d p1 = digitise(s.pivot - 0.5 * kLandmarkSpanMm * n);
  const Eigen::Vector3d p2 = digitise(s.pivot + 0.5 * kLandmarkSpanMm * n);
  const Eigen::Vector3d p3 = digitise(s.pivot + kLandmarkArmMm * arm);
  return alignedFrame(axis, C0m.transpose() * (p2 - p1), C0m.transpose() * (p3 - p1));
}

// Functional axis: a slow flexion through kFunctionalArcDeg about the protractor axis, under the
// trial's field with its own jitter; SARA against the fixed base (the tracker, single-carrier).
Eigen::Matrix3d functionalFrame(const AccuracyConfig& cfg, const Scene& s, int axis,
                                const MeasurementPipeline& plain, const DistortionField& field,
                                std::mt19937& rng) {
  MarkerNoise noise(cfg.noise, cfg.rate_hz, field, rng);
  const int frames = static_cast<int>(std::lround(cfg.rate_hz * kFunctionalSeconds));
  std::vector<PoseSample> base(static_cast<std::size_t>(frames)), carrier;
  CarrierObservation obs;
  for (int k = 0; k < frames; ++k) {
    noise.observe(s.markersAt(kFunctionalArcDeg * k / (frames - 1)), &obs);
    const CarrierPose pose = plain.solveDistal(obs);
    carrier.push_back({pose.frame, pose.origin_mm});
  }
  const SaraResult sara = solveSara(base, carrier);
  // the sign is arbitrary: orient it with the guess that the carrier sits roughly on the axis
  const Eigen::Vector3d a = sara.axis_distal[axis] < 0 ? -sara.axis_distal : sara.axis_distal;
  return alignedFrame(axis, a, Eigen::Vector3d::Unit((axis + 1) % 3));
}

struct Reading {
  AccuracyTrial trial;
  double predicted_var = 0, observed_var = 0;
};

// The neutral and reading windows through the pipeline, with the anatomical frame Ad if any.
Reading readTrial(const AccuracyConfig& cfg, const TrialSpec& spec, const Scene& s,
                  const std::optional<Eigen::Matrix3d>& Ad,
                  const std::vector<CarrierObservation>& neutral,
                  const std::vector<CarrierObservation>& reading) {
  PipelineConfig pc = pipelineConfig(cfg);
  if (Ad) pc.anatomy = AnatomicalAlignment{*Ad, Eigen::Matrix3d::Identity(), false};
  MeasurementPipeline p(pc);
  p.beginNeutral();
  for (const auto& o : neutral) p.addNeutral(o);
  p.finishNeutral();
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  truth[spec.angle_index] = spec.target_deg;
  Reading r;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < reading.size(); ++k) {
    const AngleFrame a = p.process(reading[k], nullptr);
    Eigen::Vector3d e;  // angles are circular: wrapped difference from the truth (±180° safe)
    for (int j = 0; j < 3; ++j) e[j] = wrap180(a.raw_deg[j] - truth[j]);
    if (k == 0) r.trial.frame_error_deg = e;
    sum += e;
    r.predicted_var += a.raw_sd_deg[spec.angle_index] * a.raw_sd_deg[spec.angle_index];
    r.observed_var += e[spec.angle_index] * e[spec.angle_index];
  }
  r.trial.target_deg = spec.target_deg;
  r.trial.window_error_deg = sum / static_cast<double>(reading.size());
  const Eigen::Vector3d driven =
      Ad ? Eigen::Vector3d(Ad->col(spec.axis)) : Eigen::Vector3d::Unit(spec.axis);
  const double phi = angleBetweenDeg(driven, s.axis) * kRadPerDeg;
  r.trial.axis_offset_deg = phi * kDegPerRad;
  r.trial.expected_crosstalk_deg =
      2.0 * std::asin(std::sin(phi) * std::sin(std::abs(spec.target_deg) * kRadPerDeg / 2)) *
      kDegPerRad;
  if (Ad) r.trial.calibration_axis_error_deg = r.trial.axis_offset_deg;
  return r;
}

}  // namespace

TrialOutcome runTrial(const AccuracyConfig& cfg, const TrialSpec& spec,
                      std::span<const AccuracyCalibration> calibrations, std::mt19937& rng,
                      std::mt19937& cal_rng) {
  MarkerNoise noise(cfg.noise, cfg.rate_hz, rng);
  const Scene s = makeScene(cfg, spec, rng);
  const int window = std::max(1, static_cast<int>(std::lround(cfg.rate_hz * cfg.window_s)));
  const auto neutral = captureWindow(s, 0.0, window, noise);
  const auto reading = captureWindow(s, spec.target_deg, window, noise);
  // the uncalibrated neutral pose: where the pointer's points are put into the carrier frame
  MeasurementPipeline plain(pipelineConfig(cfg));
  plain.beginNeutral();
  for (const auto& o : neutral) plain.addNeutral(o);
  plain.finishNeutral();
  TrialOutcome out;
  out.frames = window;
  for (const AccuracyCalibration cal : calibrations) {
    std::optional<Eigen::Matrix3d> Ad;
    if (cal == AccuracyCalibration::Landmarks)
      Ad = landmarkFrame(cfg, s, spec.axis, plain.neutralDistal().frame, cal_rng);
    if (cal == AccuracyCalibration::Functional)
      Ad = functionalFrame(cfg, s, spec.axis, plain, noise.field(), cal_rng);
    const Reading r = readTrial(cfg, spec, s, Ad, neutral, reading);
    out.trials.push_back(r.trial);
    out.predicted_var.push_back(r.predicted_var);
    out.observed_var.push_back(r.observed_var);
  }
  return out;
}

}  // namespace romscope::accuracy
