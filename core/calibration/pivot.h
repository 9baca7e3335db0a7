#pragma once
// Pivot calibration of a pointer (stylus) carrier (docs/anatomical-frames.md §5.1): the tip rests
// in a divot while the pointer is rotated; each frame R_i·t + p_i = pivot, stacked
// [R_i  −I][t; pivot] = −p_i and solved by least squares. Points further than 3 SD from the pivot
// are rejected once and the system solved again (SD = the first solve's rms_mm: frames whose
// ‖R_i t + p_i − pivot‖ exceeds 3·rms_mm are dropped).
#include <span>

#include <Eigen/Core>

#include "core/calibration/functional.h"

namespace romscope {

struct PivotLimits {
  int min_frames = 30;
  double min_rotation_deg = 15.0;  // about at least two axes: else the tip is unobservable
};

struct PivotResult {
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero();    // tip offset in the pointer's frame
  Eigen::Vector3d pivot_mm = Eigen::Vector3d::Zero();  // the divot, in the poses' frame
  double rms_mm = 0;  // √(mean ‖R_i t + p_i − pivot‖²) over the frames kept
  double max_mm = 0;
  // Span of the pointer's orientations about its second axis: with w_i = logSO3(R̄ᵀR_i) (R̄ =
  // meanRotation of the kept frames) and σ₂² the second-largest eigenvalue of the covariance of
  // the w_i, rotation_deg = 2√3·σ₂ in degrees, which reads as the full range 2a of a uniform
  // sweep over ±a. Checked against min_rotation_deg (on all frames, and again on those kept).
  double rotation_deg = 0;
  int frames = 0;    // frames kept
  int rejected = 0;  // frames dropped as outliers
};

// Throws CalibrationError for too few frames or too little rotation about two axes.
PivotResult solvePivot(std::span<const PoseSample> pointer, const PivotLimits& limits = {});

}  // namespace romscope
