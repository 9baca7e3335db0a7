#pragma once
// Functional joint centres and axes from the poses of the two carriers either side of a joint
// over a movement (docs/anatomical-frames.md §3.2–§4.1): SCoRE (Ehrig 2006) for a ball joint
// (hip, shoulder), SARA (Ehrig 2007) for a hinge (knee, elbow). Both solve the same 3N×6 system
//   [R_p,i  −R_d,i] [c_p; c_d] = o_d,i − o_p,i
// by SVD. Neither carrier has to be still. Poses are carrier frames in tracker coordinates
// (CarrierPose::frame, CarrierPose::origin_mm); results are in each carrier's own frame.
#include <span>

#include <Eigen/Core>

namespace romscope {

struct PoseSample {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // carrier axes in tracker coordinates
  Eigen::Vector3d o_mm = Eigen::Vector3d::Zero();   // carrier origin in tracker coordinates
};

// When a functional trial is refused (CalibrationError with the figure and the limit).
struct FunctionalLimits {
  int min_frames = 30;
  double min_motion_deg = 20.0;  // span of the relative rotation (see motionSpanDeg)
  // SCoRE: s_min/s_max of A below this = ill-posed. It depends only on the relative rotations
  // (≈ 0.04–0.06 for a 20° star-arc or circles, 0.1–0.14 at 45°; 0 for an exact hinge), but
  // marker noise alone lifts a pure hinge to ≈ 0.002 (0.25 mm) – 0.007 (1 mm), where SCoRE's
  // centre slides 20–175 mm along the axis (simulated), so 1e-3 would let hinges through.
  double min_singular_ratio = 0.02;
  double max_sara_quality = 0.25;   // SARA: s6/(s4+s5) above this = not a hinge
  double min_sara_s5_ratio = 1e-3;  // SARA: s5/s1 below this = axis not determined
};

struct ScoreResult {
  Eigen::Vector3d centre_proximal_mm = Eigen::Vector3d::Zero();  // in the proximal carrier frame
  Eigen::Vector3d centre_distal_mm = Eigen::Vector3d::Zero();    // in the distal carrier frame
  double gap_rms_mm = 0;  // RMS over frames of ‖R_p c_p + o_p − R_d c_d − o_d‖ (the QC figure)
  double gap_max_mm = 0;
  double singular_ratio = 0;  // s_min/s_max of A
  double motion_deg = 0;      // motionSpanDeg of the trial
  int frames = 0;
};

struct SaraResult {
  Eigen::Vector3d axis_proximal = Eigen::Vector3d::UnitZ();     // unit, proximal carrier frame
  Eigen::Vector3d axis_distal = Eigen::Vector3d::UnitZ();       // unit, distal carrier frame
  Eigen::Vector3d point_proximal_mm = Eigen::Vector3d::Zero();  // a point on the axis
  Eigen::Vector3d point_distal_mm = Eigen::Vector3d::Zero();    // the same point, distal frame
  double quality = 0;  // s6/(s4+s5) (pyCGM2's ratio): ≈ 0 for a perfect hinge
  double motion_deg = 0;
  int frames = 0;
};

// Largest angle (deg) between the relative orientations R_pᵀ·R_d of any two frames, evaluated on
// at most 256 evenly spaced frames (first and last included). Throws CalibrationError when the
// spans differ in length; 0 for fewer than two frames.
double motionSpanDeg(std::span<const PoseSample> proximal, std::span<const PoseSample> distal);

// Throw CalibrationError when the spans differ in length, or a limit above is not met.
ScoreResult solveScore(std::span<const PoseSample> proximal, std::span<const PoseSample> distal,
                       const FunctionalLimits& limits = {});
// The axis sign is arbitrary; the caller orients it with an anatomical guess.
SaraResult solveSara(std::span<const PoseSample> proximal, std::span<const PoseSample> distal,
                     const FunctionalLimits& limits = {});

}  // namespace romscope
