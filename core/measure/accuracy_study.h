#pragma once
// The seed paper's Table 1 protocol in simulation: a virtual protractor turns a phantom carrier to
// known angles about its flexion (group A, Z), abduction (B, X) and rotation (C, Y) axes, the
// paper's single-carrier Z-Y-X mode. The protractor's axis is off the carrier's axis by a random
// 0–max° per trial, so all three angles are scored: the driven angle's error and the cross-talk
// into the other two. Group D straps the carrier 20° off the protractor axis and reads it without
// calibration, with pointer landmarks, and with a functional (SARA) axis. Every reading is scored
// as one frame and as the mean of a still window, against a neutral from a still window.
// The marker error model is accuracy_noise.h (default: polaris, distortion + jitter).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/rigid_fit.h"
#include "core/measure/accuracy_noise.h"
#include "core/tracking/carrier.h"

namespace romscope {

enum class AccuracyCalibration { None, Landmarks, Functional };
const char* calibrationName(AccuracyCalibration c);  // "none", "landmarks", "functional"

struct AccuracyConfig {
  NoiseConfig noise;
  double rate_hz = 60.0;
  double window_s = 1.0;  // still window for the neutral and for each reading
  int trials_per_group = 10;
  std::uint32_t seed = 20160701;
  double max_misalignment_deg = 2.0;  // protractor axis vs carrier axis, uniform 0..max per trial
  double strap_offset_deg = 20.0;     // group D: carrier strapped this far off the protractor axis
  double pointer_rms3d_mm = 1.0;      // landmark digitising error per point
  AccuracyCalibration calibration = AccuracyCalibration::Functional;  // groups A–C
  bool group_d = true;
  std::string setup = "recommended";
  CarrierDefinition phantom = ndiFourMarker();
  FitSolver solver = FitSolver::ClosedForm;

  static CarrierDefinition ndiFourMarker();  // NDI 8700339 layout (romscope's recommendation)
  static CarrierDefinition paperTriangle();  // 3-marker triangle (the paper's; geometry assumed)
  // The paper's set-up: its triangle, Gauss–Newton, no calibration. romscope's: 4-marker
  // carrier, closed form, functional axis. Both: 1 s windows at 60 Hz, the same noise model.
  static AccuracyConfig paperSetup();
  static AccuracyConfig recommendedSetup();
};

struct ErrorStats {
  double mean_deg = 0;       // mean |error| over the trials
  double variance_deg2 = 0;  // sample variance of |error|
  double max_deg = 0;        // largest |error|
};

struct ReadingErrors {
  ErrorStats driven;     // the protractor's angle: |reading − target|
  ErrorStats crosstalk;  // the two other angles (truth 0): the larger |reading| of the two
};

struct AccuracyTrial {
  double target_deg = 0;
  double axis_offset_deg = 0;  // protractor axis vs the axis the reading uses (carrier/anatomical)
  double expected_crosstalk_deg = 0;  // 2·asin(sin φ·sin(θ/2)) ≈ θ·sin φ: tilt of the driven axis
  double calibration_axis_error_deg = 0;  // calibrated axis vs protractor axis (0: none)
  Eigen::Vector3d frame_error_deg = Eigen::Vector3d::Zero();   // one frame − truth, a1 a2 a3
  Eigen::Vector3d window_error_deg = Eigen::Vector3d::Zero();  // window mean − truth
};

struct AccuracyGroup {
  std::string name;     // "A", "B", "C", "D"
  std::string motion;   // "flexion/extension (Z, angle 1)", …
  int angle_index = 0;  // which Z-Y-X angle the protractor drives
  AccuracyCalibration calibration = AccuracyCalibration::None;
  std::vector<AccuracyTrial> trials;
  ReadingErrors single_frame, window;
  double predicted_frame_sd_deg = 0;  // RMS over frames of the pipeline's predicted SD (driven)
  double observed_frame_sd_deg = 0;   // RMS over frames of (per-frame driven angle − target)
  double max_calibration_axis_error_deg = 0;
};

struct AccuracyReport {
  AccuracyConfig config;
  std::string noise_model;  // NoiseConfig::describe()
  std::string protocol;     // one paragraph: carrier, solver, windows, misalignment, lever arm
  std::vector<AccuracyGroup> groups;  // A, B, C; then D none, D landmarks, D functional
};

// Throws CalibrationError when a functional trial cannot be solved.
AccuracyReport runAccuracyStudy(const AccuracyConfig& config = {});

}  // namespace romscope
