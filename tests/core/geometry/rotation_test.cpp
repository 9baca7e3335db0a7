// Tests core/geometry/rotation.cpp.
#include "core/geometry/rotation.h"

#include <random>

#include <doctest/doctest.h>

#include "test_points.h"

using namespace romscope;

TEST_CASE("exp and log are inverse, including near 0 and near pi") {
  std::mt19937 rng(4);
  for (double angle : {1e-12, 1e-6, 0.3, 2.0, kPi - 1e-6}) {
    Eigen::Vector3d axis = Eigen::Vector3d::Random().normalized();
    const Eigen::Vector3d w = axis * angle;
    CHECK((logSO3(expSO3(w)) - w).norm() < 1e-9 * std::max(1.0, angle));
  }
}

TEST_CASE("rotation angle between is accurate for tiny angles") {
  const Eigen::Matrix3d A = expSO3({0.3, -0.5, 1.1});
  for (double tiny : {1e-14, 1e-11, 1e-8, 1e-3}) {
    const Eigen::Matrix3d B = A * expSO3(Eigen::Vector3d(0, tiny, 0));
    CHECK(rotationAngleBetween(A, B) == doctest::Approx(tiny).epsilon(1e-3));
  }
}

TEST_CASE("mean rotation of symmetric perturbations is the centre") {
  const Eigen::Matrix3d centre = expSO3({0.2, 0.4, -0.1});
  std::vector<Eigen::Matrix3d> set;
  for (int axis = 0; axis < 3; ++axis)
    for (double s : {-1.0, 1.0})
      set.push_back(centre * expSO3(Eigen::Vector3d::Unit(axis) * 0.05 * s));
  CHECK(rotationAngleBetween(meanRotation(set), centre) < 1e-12);
  CHECK(projectToSO3(2.0 * centre).isApprox(centre, 1e-12));
  Eigen::Matrix3d reflect = centre;
  reflect.col(2) *= -1;
  CHECK(projectToSO3(reflect).determinant() == doctest::Approx(1.0));
}
