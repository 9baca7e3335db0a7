#pragma once
// Small rotation helpers shared by the fit, the averaging and the uncertainty model.
#include <span>

#include <Eigen/Core>

namespace romscope {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

Eigen::Matrix3d skew(const Eigen::Vector3d& v);
// exp([w]×) for a rotation vector w (rad), exact for every angle.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& w);
// Rotation vector of R (inverse of expSO3), accurate near 0 and near π.
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
// Angle (rad) of Aᵀ·B, accurate down to 1e-15 rad (uses the skew part, not acos of the trace).
double rotationAngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);
// Nearest rotation (Frobenius) to an arbitrary 3×3 matrix, det = +1.
Eigen::Matrix3d projectToSO3(const Eigen::Matrix3d& M);

// Chordal L2 mean of rotations: the rotation nearest to their arithmetic mean.
Eigen::Matrix3d meanRotation(std::span<const Eigen::Matrix3d> rotations);

}  // namespace romscope
