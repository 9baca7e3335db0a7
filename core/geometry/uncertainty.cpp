#include "core/geometry/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "core/geometry/rotation.h"

namespace romscope {

Eigen::Matrix3d rotationCovariance(std::span<const Eigen::Vector3d> pts, double sigma_mm) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d c = p - centroid;
    inertia += c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose();
  }
  return sigma_mm * sigma_mm * inertia.inverse();
}

std::optional<Eigen::Matrix3d> eulerAngleCovariance(const EulerSequence& seq,
                                                    const Eigen::Vector3d& angles,
                                                    const Eigen::Matrix3d& body_cov) {
  // ω = M·ȧ, so ȧ = M⁻¹·ω; |det M| = |cos a2| (Cardan) or |sin a2| (proper Euler)
  const Eigen::Matrix3d M = eulerRateMatrix(seq, angles);
  const double det = M.determinant();
  if (std::abs(det) < 1e-12) return std::nullopt;
  const Eigen::Matrix3d Minv = M.inverse();
  return (Minv * body_cov * Minv.transpose()) * (kDegPerRad * kDegPerRad);
}

Eigen::Vector3d eulerAngleSd(const EulerSequence& seq, const Eigen::Vector3d& angles,
                             const Eigen::Matrix3d& body_cov) {
  const auto cov = eulerAngleCovariance(seq, angles, body_cov);
  if (!cov) {
    // at gimbal lock only a2 is defined; its axis is e_j in the final frame (a3 = 0)
    const double inf = std::numeric_limits<double>::infinity();
    const int j = seq.axes[1];
    return {inf, std::sqrt(std::max(0.0, body_cov(j, j))) * kDegPerRad, inf};
  }
  return cov->diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace romscope
