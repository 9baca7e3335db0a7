#pragma once
// One physical trial of the accuracy study (accuracy_study.h), internal to romscope_measure:
// the scene (carrier on a protractor, its axis off the carrier's), the neutral and reading
// windows, and each calibration's reading of those same frames.
#include <random>
#include <span>
#include <vector>

#include "core/measure/accuracy_study.h"

namespace romscope::accuracy {

struct TrialSpec {
  int axis = 2;         // carrier-frame axis the protractor nominally turns about (0 X, 1 Y, 2 Z)
  int angle_index = 0;  // that axis's place in Z-Y-X
  double target_deg = 0;
  double offset_deg = 0;       // protractor axis off the carrier axis: exactly this, or
  bool random_offset = false;  // uniform 0..offset_deg
};

// Same field, axis and frames for every calibration listed: their differences are the calibration.
struct TrialOutcome {
  std::vector<AccuracyTrial> trials;                // one per calibration, in order
  std::vector<double> predicted_var, observed_var;  // per calibration: sums over frames (driven)
  int frames = 0;                                   // reading frames per calibration
};

// rng: the trial's stream (field, axis, window noise); cal_rng: the calibrations' own data
// (pointer error, functional trial jitter), so that adding a calibration leaves the rest alone.
TrialOutcome runTrial(const AccuracyConfig& cfg, const TrialSpec& spec,
                      std::span<const AccuracyCalibration> calibrations, std::mt19937& rng,
                      std::mt19937& cal_rng);

}  // namespace romscope::accuracy
