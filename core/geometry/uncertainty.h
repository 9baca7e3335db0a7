#pragma once
// First-order propagation of marker noise to rotation and angle standard deviations.
//
// Marker i measured as R·cᵢ + t + eᵢ with eᵢ ~ N(0, σ²I) per axis. The least-squares rotation
// error δθ (small rotation in the model frame, R̂ = R·exp([δθ]×)) has covariance
// σ²·I_c⁻¹ with I_c = Σ(|cᵢ|²I − cᵢcᵢᵀ), the inertia tensor of the centred model points
// (docs/clinical-rom.md §4). The closed-form fit reaches this bound to first order.
#include <optional>
#include <span>

#include <Eigen/Core>

#include "core/geometry/euler.h"

namespace romscope {

// Covariance (rad²) of the fitted rotation's body-frame error for per-axis marker noise σ (mm).
Eigen::Matrix3d rotationCovariance(std::span<const Eigen::Vector3d> model_points, double sigma_mm);

// Covariance (deg²) of the Euler angles given the body-frame covariance (rad²) of R; nullopt at
// gimbal lock, where a1 and a3 are undefined.
std::optional<Eigen::Matrix3d> eulerAngleCovariance(const EulerSequence& sequence,
                                                    const Eigen::Vector3d& angles_rad,
                                                    const Eigen::Matrix3d& body_covariance);

// Standard deviation (deg) of each Euler angle given the body-frame covariance of R.
// Returns +inf for the angles that are undefined at gimbal lock.
Eigen::Vector3d eulerAngleSd(const EulerSequence& sequence, const Eigen::Vector3d& angles_rad,
                             const Eigen::Matrix3d& body_covariance);

// Per-axis σ (mm) from a 3D RMS figure (e.g. NDI's 0.25 mm volumetric RMS): σ = rms/√3.
inline double perAxisSigma(double rms3d_mm) {
  return rms3d_mm / 1.7320508075688772;
}

}  // namespace romscope
