#pragma once
// Shared helpers for the geometry tests: random rotations and marker sets.
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace romscope::test {

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline std::vector<Eigen::Vector3d> randomMarkers(std::mt19937& rng, int count, double spread_mm) {
  std::uniform_real_distribution<double> u(-spread_mm, spread_mm);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < count; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

}  // namespace romscope::test
