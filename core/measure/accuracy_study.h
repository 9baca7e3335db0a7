#pragma once
// The seed paper's Table 1 protocol in simulation: a virtual protractor turns a phantom carrier to
// known angles about its flexion (group A, Z), abduction (B, X) and rotation (C, Y) axes; neutral
// and each reading come from a still window; every group is run through the closed-form and the
// Gauss–Newton solver on the same noisy marker data, in the paper's single-carrier Z-Y-X mode.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/tracking/carrier.h"

namespace romscope {

struct AccuracyConfig {
  double noise_rms3d_mm = 0.25;  // isotropic white noise per marker and frame, 3D RMS
  double rate_hz = 60.0;
  double window_s = 1.0;  // still window for the neutral and for each reading
  int trials_per_group = 10;
  std::uint32_t seed = 20160701;
  CarrierDefinition phantom = defaultPhantom();
  static CarrierDefinition defaultPhantom();  // 4-marker asymmetric carrier (NDI 8700339 layout)
};

struct SolverErrors {
  double mean_deg = 0;       // mean |error| over the trials
  double variance_deg2 = 0;  // sample variance of |error|
  double max_deg = 0;        // largest |error|
};

struct AccuracyTrial {
  double target_deg = 0;
  double closed_form_deg = 0;  // reading: mean of the window's per-frame angles
  double gauss_newton_deg = 0;
};

struct AccuracyGroup {
  std::string name;     // "A", "B", "C"
  std::string motion;   // "flexion/extension (Z)", …
  int angle_index = 0;  // which Z-Y-X angle the protractor drives
  std::vector<AccuracyTrial> trials;
  SolverErrors closed_form, gauss_newton;
  double predicted_frame_sd_deg = 0;     // RMS over frames of the pipeline's predicted SD
  double observed_frame_sd_deg = 0;      // RMS over frames of (per-frame angle − target)
  double predicted_reading_sd_deg = 0;   // predicted SD of one reading (window mean)
  double max_solver_difference_deg = 0;  // largest |closed form − Gauss–Newton| per frame
};

struct AccuracyReport {
  AccuracyConfig config;
  std::string noise_model;  // one sentence stating the model
  std::array<AccuracyGroup, 3> groups;
};

AccuracyReport runAccuracyStudy(const AccuracyConfig& config = {});

}  // namespace romscope
