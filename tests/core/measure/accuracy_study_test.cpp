// Tests core/measure/accuracy_study.cpp and accuracy_noise.cpp: an accuracy study that can fail.
// Each case would catch a flattering model: noise that averages away, a protractor exactly on the
// carrier axis, a calibration that is not applied.
#include "core/measure/accuracy_study.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"

using namespace romscope;

namespace {

AccuracyConfig quick(NoiseModel model, int trials = 6) {
  AccuracyConfig c;
  c.noise.model = model;
  c.trials_per_group = trials;
  c.group_d = false;
  c.calibration = AccuracyCalibration::None;
  c.max_misalignment_deg = 0;
  return c;
}

// RMS over groups A–C and their trials of the window reading's driven-angle error.
double drivenRms(const AccuracyReport& r) {
  double ss = 0;
  int n = 0;
  for (const auto& g : r.groups)
    for (const auto& t : g.trials) ss += std::pow(t.window_error_deg[g.angle_index], 2), ++n;
  return std::sqrt(ss / n);
}

// Tilt (deg) of the driven axis in the reading: the cross-talk as one exact figure.
double readTilt(const AccuracyGroup& g, const AccuracyTrial& t) {
  Eigen::Vector3d deg = t.window_error_deg;
  deg[g.angle_index] += t.target_deg;
  const Eigen::Matrix3d R = composeEuler(*parseEulerSequence("ZYX"), deg * kRadPerDeg);
  const int axis = 2 - g.angle_index;  // Z-Y-X: angle 1 about Z, 2 about Y, 3 about X
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  return std::atan2((R * e).cross(e).norm(), (R * e).dot(e)) * kDegPerRad;
}

const AccuracyGroup& groupD(const AccuracyReport& r, AccuracyCalibration c) {
  for (const auto& g : r.groups)
    if (g.name == "D" && g.calibration == c) return g;
  FAIL("no group D " << calibrationName(c));
  return r.groups.front();
}

}  // namespace

TEST_CASE("white model, protractor on the axis: the old targets, the predicted SD, a seed") {
  AccuracyConfig c = quick(NoiseModel::White, 10);
  const AccuracyReport r = runAccuracyStudy(c);
  CHECK(r.noise_model.find("0.250 mm 3D RMS") != std::string::npos);
  REQUIRE(r.groups.size() == 3);
  for (const auto& g : r.groups) {
    INFO("group " << g.name);
    CHECK(g.trials.size() == 10);
    CHECK(g.window.driven.max_deg <= 0.10);
    // the stats are those of the trials' own driven errors, recomputed here
    double sum = 0, largest = 0;
    for (const auto& t : g.trials) {
      const double e = std::abs(t.window_error_deg[g.angle_index]);
      sum += e;
      largest = std::max(largest, e);
    }
    CHECK(g.window.driven.mean_deg == doctest::Approx(sum / static_cast<double>(g.trials.size())));
    CHECK(g.window.driven.max_deg == doctest::Approx(largest));
    CHECK(g.observed_frame_sd_deg == doctest::Approx(g.predicted_frame_sd_deg).epsilon(0.10));
    for (const auto& t : g.trials) CHECK(t.axis_offset_deg < 1e-9);
  }
  CHECK(r.groups[0].trials.back().target_deg == 150);
  CHECK(r.groups[1].trials.back().target_deg == 180);
  // reproducible with a seed, different with another
  const AccuracyReport again = runAccuracyStudy(c);
  c.seed += 1;
  const AccuracyReport other = runAccuracyStudy(c);
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t t = 0; t < 10; ++t) {
      CHECK(again.groups[k].trials[t].window_error_deg == r.groups[k].trials[t].window_error_deg);
      CHECK(other.groups[k].trials[t].window_error_deg != r.groups[k].trials[t].window_error_deg);
    }
  AccuracyConfig none = quick(NoiseModel::White, 3);
  none.noise.white_rms3d_mm = 0;
  for (const auto& g : runAccuracyStudy(none).groups) CHECK(g.single_frame.driven.max_deg < 1e-9);
}

TEST_CASE("polaris distortion survives averaging; white noise shrinks like 1/sqrt(N)") {
  const auto ratio = [](NoiseModel model) {
    AccuracyConfig one = quick(model, 8), sixty = quick(model, 8);
    one.window_s = 1.0 / 60;  // one frame for the neutral and one for the reading
    return drivenRms(runAccuracyStudy(sixty)) / drivenRms(runAccuracyStudy(one));
  };
  const double white = ratio(NoiseModel::White), polaris = ratio(NoiseModel::Polaris);
  INFO("window-mean / single-frame RMS error: white " << white << ", polaris " << polaris);
  CHECK(white < 0.25);  // 1/sqrt(60) = 0.13
  CHECK(polaris > 0.4);
  // without jitter every frame of a window is displaced alike: the mean is the single frame
  AccuracyConfig still = quick(NoiseModel::Polaris, 4);
  still.noise.jitter_rms3d_mm = 0;
  const AccuracyReport r = runAccuracyStudy(still);
  for (const auto& g : r.groups) {
    CHECK(g.window.driven.max_deg > 1e-3);
    for (const auto& t : g.trials)
      CHECK((t.window_error_deg - t.frame_error_deg).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("a misaligned protractor: cross-talk = 2 asin(sin phi sin(theta/2)) ~ theta sin phi") {
  AccuracyConfig c = quick(NoiseModel::White, 10);
  c.noise.white_rms3d_mm = 0;
  c.max_misalignment_deg = 2;
  const AccuracyReport r = runAccuracyStudy(c);
  double largest = 0;
  for (const auto& g : r.groups) {
    INFO("group " << g.name);
    for (const auto& t : g.trials) {
      CHECK(t.axis_offset_deg <= 2.0);
      CHECK(readTilt(g, t) == doctest::Approx(t.expected_crosstalk_deg).epsilon(1e-6));
      // small angles: the tilt is theta·sin(phi)
      if (std::abs(t.target_deg) <= 20)
        CHECK(t.expected_crosstalk_deg ==
              doctest::Approx(std::abs(t.target_deg) * std::sin(t.axis_offset_deg * kRadPerDeg))
                  .epsilon(0.01));
      largest = std::max(largest, t.expected_crosstalk_deg);
    }
    CHECK(g.window.crosstalk.max_deg > 0.5 * largest);
    CHECK(g.window.driven.max_deg < 0.1);  // the driven angle's error is second order in phi
  }
  CHECK(largest > 1.0);
  // the angle each other angle takes: at most the tilt, at least tilt/sqrt(2) (flexion, Z)
  for (const auto& t : r.groups[0].trials) {
    const double larger =
        std::max(std::abs(t.window_error_deg[1]), std::abs(t.window_error_deg[2]));
    CHECK(larger <= 1.01 * t.expected_crosstalk_deg + 1e-9);
    CHECK(larger >= 0.69 * t.expected_crosstalk_deg);
  }
}

TEST_CASE(
    "group D: 20 deg strapping shows large cross-talk; landmarks and a functional axis cut it") {
  AccuracyConfig c;  // the recommended set-up, polaris noise
  c.trials_per_group = 6;
  const AccuracyReport r = runAccuracyStudy(c);
  REQUIRE(r.groups.size() == 6);
  const auto& none = groupD(r, AccuracyCalibration::None);
  const auto& marks = groupD(r, AccuracyCalibration::Landmarks);
  const auto& func = groupD(r, AccuracyCalibration::Functional);
  CHECK(none.window.crosstalk.max_deg > 20);  // 2 asin(sin 20° sin 75°) = 38.6° at 150°
  CHECK(none.window.driven.max_deg > 1);
  for (const auto& t : none.trials) CHECK(t.axis_offset_deg == doctest::Approx(20));
  // pointer: 1 mm per point over an 80 mm span, ≈ 0.8° RMS of axis error
  CHECK(marks.max_calibration_axis_error_deg > 0.1);
  CHECK(marks.max_calibration_axis_error_deg < 3);
  CHECK(marks.window.crosstalk.max_deg < 0.15 * none.window.crosstalk.max_deg);
  CHECK(func.max_calibration_axis_error_deg < 0.5);
  CHECK(func.window.crosstalk.max_deg < 0.6);
  CHECK(func.window.crosstalk.max_deg < marks.window.crosstalk.max_deg);
  // the pipeline applies the calibration: the tilt read is the one the calibrated axis leaves
  for (const auto* g : {&marks, &func})
    for (const auto& t : g->trials) {
      CHECK(t.calibration_axis_error_deg == t.axis_offset_deg);
      CHECK(std::abs(readTilt(*g, t) - t.expected_crosstalk_deg) < 0.3);
    }
  // every calibration read the same frames: identical scenes, different frames of reference
  CHECK(none.trials[2].target_deg == func.trials[2].target_deg);
}

TEST_CASE("paper set-up: its triangle reads noisier and, uncalibrated, keeps the misalignment") {
  AccuracyConfig paper = AccuracyConfig::paperSetup(), ours = AccuracyConfig::recommendedSetup();
  paper.trials_per_group = ours.trials_per_group = 5;
  paper.group_d = ours.group_d = false;
  const AccuracyReport p = runAccuracyStudy(paper), o = runAccuracyStudy(ours);
  CHECK(p.config.phantom.markers_mm.size() == 3);
  CHECK(p.protocol.find("Gauss-Newton") != std::string::npos);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("group " << p.groups[k].name);
    CHECK(p.groups[k].predicted_frame_sd_deg > o.groups[k].predicted_frame_sd_deg);
    CHECK(o.groups[k].calibration == AccuracyCalibration::Functional);
    CHECK(o.groups[k].window.crosstalk.max_deg < p.groups[k].window.crosstalk.max_deg);
  }
}

TEST_CASE(
    "distortion field: the stated RMS over the volume, smooth at 10 mm, decorrelated at 600") {
  std::mt19937 rng(7);
  const DistortionField f(0.25, 300, rng);
  CHECK(f.rmsOverVolume() == doctest::Approx(0.25).epsilon(1e-9));
  double near = 0, far = 0;
  const auto samples = polarisVolumeSamples();
  CHECK(samples.size() == 512);
  for (const auto& x : samples) {
    near += (f(x) - f(x + Eigen::Vector3d(10, 0, 0))).squaredNorm();
    far += (f(x) - f(x + Eigen::Vector3d(600, 0, 0))).squaredNorm();
  }
  const double n = static_cast<double>(samples.size());
  CHECK(std::sqrt(near / n) < 0.1 * 0.25);  // ≈ 0.033·RMS for exp(−r²/2ℓ²)
  CHECK(std::sqrt(far / n) > 0.8 * 0.25);   // ≈ 1.3·RMS
  CHECK(DistortionField().rmsOverVolume() == 0);
}

TEST_CASE("jitter: AR(1) with the stated time constant, white at tau 0") {
  const auto lag1 = [](double tau) {
    NoiseConfig n;
    n.distortion_rms3d_mm = 0;
    n.jitter_tau_s = tau;
    std::mt19937 rng(11);
    MarkerNoise noise(n, 60.0, rng);
    const std::vector<Eigen::Vector3d> at{Eigen::Vector3d(0, 0, -1400)};
    CarrierObservation obs;
    std::vector<double> x;
    for (int k = 0; k < 6000; ++k) noise.observe(at, &obs), x.push_back(obs.position_mm[0].x());
    double ss = 0, lag = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      ss += x[k] * x[k];
      if (k > 0) lag += x[k] * x[k - 1];
    }
    CHECK(std::sqrt(3 * ss / x.size()) == doctest::Approx(0.08).epsilon(0.15));
    return lag / ss;
  };
  CHECK(lag1(0.1) == doctest::Approx(std::exp(-1.0 / 6)).epsilon(0.05));
  CHECK(std::abs(lag1(0.0)) < 0.05);
}
