#pragma once
// Rigid fit of corresponding 3D points: measured ≈ R·model + t (least squares).
//
// Two solvers:
//  - ClosedForm: Horn's unit-quaternion method. The largest eigenvalue of Horn's 4×4 matrix is
//    found by Newton iteration on its characteristic polynomial (Theobald's QCP) and the
//    eigenvector from an adjugate column, with Eigen's symmetric eigensolver as the fallback for
//    degenerate cases. A unit quaternion is always a proper rotation, so a reflection is never
//    returned (the reflection guard is built into the method).
//  - GaussNewton: the seed paper's iteration on rotation + translation, stopped when the 1-norm of
//    the parameter step falls under a threshold. Kept for reproduction and cross-checking.
#include <span>

#include <Eigen/Core>

namespace romscope {

enum class FitSolver { ClosedForm, GaussNewton };

struct FitOptions {
  FitSolver solver = FitSolver::ClosedForm;
  double gn_step_tolerance = 1e-13;  // stop when |Δ|₁ (rad + mm, centred) falls under this
  int gn_max_iterations = 60;        // give up (ok = false) after this many steps
  // false: skip the conditioning (it depends on the model points only, so a caller fitting the
  // same carrier every frame computes it once with fitConditioning())
  bool compute_conditioning = true;
};

// Conditioning below this (see RigidFit::conditioning) means near-collinear markers.
inline constexpr double kIllConditionedBelow = 0.1;

struct RigidFit {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // model → measured rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // model → measured translation (mm)
  double rms_mm = 0.0;      // weighted RMS distance between R·model + t and measured
  double conditioning = 0;  // sqrt(λmin/λmax) of the model's inertia tensor: 1 ideal, 0 collinear
  bool ill_conditioned = true;  // conditioning < kIllConditionedBelow
  bool ok = false;              // false: fewer than 3 points, zero weight, or no convergence
  int iterations = 0;           // Newton (closed form) or Gauss–Newton steps taken
};

// model and measured have the same length (≥ 3); weights empty or the same length, ≥ 0.
RigidFit fitRigid(std::span<const Eigen::Vector3d> model, std::span<const Eigen::Vector3d> measured,
                  std::span<const double> weights = {}, const FitOptions& options = {});

RigidFit fitRigidClosedForm(std::span<const Eigen::Vector3d> model,
                            std::span<const Eigen::Vector3d> measured,
                            std::span<const double> weights = {}, bool compute_conditioning = true);

RigidFit fitRigidGaussNewton(std::span<const Eigen::Vector3d> model,
                             std::span<const Eigen::Vector3d> measured,
                             std::span<const double> weights, const FitOptions& options);

// Inertia-tensor conditioning of a point set: sqrt(λmin/λmax) of Σ w(|c|²I − ccᵀ), c centred.
double fitConditioning(std::span<const Eigen::Vector3d> points,
                       std::span<const double> weights = {});

}  // namespace romscope
