// Tests core/geometry/uncertainty.cpp against Monte Carlo and the closed-form triangle results.
#include "core/geometry/uncertainty.h"

#include <random>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"

using namespace romscope;

TEST_CASE("equilateral triangle: sigma/a about the normal, sqrt(2) sigma/a in plane") {
  const double a = 75.0, sigma = 0.144;
  const std::vector<Eigen::Vector3d> tri = {
      {0, 0, 0}, {a, 0, 0}, {a / 2, a * std::sqrt(3.0) / 2, 0}};
  const Eigen::Matrix3d cov = rotationCovariance(tri, sigma);
  CHECK(std::sqrt(cov(2, 2)) == doctest::Approx(sigma / a).epsilon(1e-9));
  CHECK(std::sqrt(cov(0, 0)) == doctest::Approx(std::sqrt(2.0) * sigma / a).epsilon(1e-9));
  CHECK(std::sqrt(cov(1, 1)) == doctest::Approx(std::sqrt(2.0) * sigma / a).epsilon(1e-9));
}

TEST_CASE("predicted angle SD matches Monte Carlo within 5 percent") {
  const std::vector<Eigen::Vector3d> model = {{0, 0, 0}, {90, 0, 0}, {25, 70, 0}, {60, 30, 40}};
  const double sigma = perAxisSigma(0.25);
  const auto seq = *parseEulerSequence("ZXY");
  const Eigen::Vector3d truth(40 * kRadPerDeg, 15 * kRadPerDeg, -20 * kRadPerDeg);
  const Eigen::Matrix3d R = composeEuler(seq, truth);
  const Eigen::Vector3d predicted = eulerAngleSd(seq, truth, rotationCovariance(model, sigma));

  std::mt19937 rng(17);
  std::normal_distribution<double> n(0, sigma);
  const int trials = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> meas(model.size());
  for (int k = 0; k < trials; ++k) {
    for (std::size_t i = 0; i < model.size(); ++i)
      meas[i] = R * model[i] + Eigen::Vector3d(n(rng), n(rng), n(rng));
    const RigidFit fit = fitRigidClosedForm(model, meas);
    const Eigen::Vector3d d = decomposeEuler(fit.R, seq).deg() - truth * kDegPerRad;
    sum += d;
    sum2 += d.cwiseProduct(d);
  }
  const Eigen::Vector3d mean = sum / trials;
  const Eigen::Vector3d sd = (sum2 / trials - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int i = 0; i < 3; ++i) CHECK(sd[i] == doctest::Approx(predicted[i]).epsilon(0.05));
}

TEST_CASE("angle SD grows without bound toward gimbal lock") {
  const std::vector<Eigen::Vector3d> model = {{0, 0, 0}, {90, 0, 0}, {25, 70, 0}};
  const Eigen::Matrix3d cov = rotationCovariance(model, 0.1);
  const auto seq = *parseEulerSequence("ZYX");
  const Eigen::Vector3d far = eulerAngleSd(seq, {0.1, 0.2, 0.3}, cov);
  const Eigen::Vector3d near = eulerAngleSd(seq, {0.1, kPi / 2 - 1e-3, 0.3}, cov);
  CHECK(near[0] > 100 * far[0]);
  const Eigen::Vector3d at = eulerAngleSd(seq, {0.1, kPi / 2, 0.0}, cov);
  CHECK(std::isinf(at[0]));
  CHECK(std::isfinite(at[1]));
}
