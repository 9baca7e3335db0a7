// Tests core/geometry/rigid_fit.cpp and gauss_newton_fit.cpp.
#include "core/geometry/rigid_fit.h"

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "test_points.h"

using namespace romscope;

namespace {

std::vector<Eigen::Vector3d> transform(const std::vector<Eigen::Vector3d>& pts,
                                       const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : pts) out.push_back(R * p + t);
  return out;
}

double angleDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return rotationAngleBetween(A, B) * kDegPerRad;
}

}  // namespace

TEST_CASE("closed form recovers an exact pose for 3 to 8 markers") {
  std::mt19937 rng(1);
  for (int n = 3; n <= 8; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      const auto model = test::randomMarkers(rng, n, 60);
      const Eigen::Matrix3d R = test::randomRotation(rng);
      const Eigen::Vector3d t(100 * trial % 7, -300, -1500);
      const auto meas = transform(model, R, t);
      const RigidFit fit = fitRigidClosedForm(model, meas);
      REQUIRE(fit.ok);
      CHECK(angleDeg(fit.R, R) < 1e-9);
      CHECK((fit.t - t).norm() < 1e-8);
      CHECK(fit.rms_mm < 1e-8);
      CHECK(fit.R.determinant() == doctest::Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("closed form handles 180 degree rotations (degenerate top eigenvalue path)") {
  const std::vector<Eigen::Vector3d> model = {{0, 0, 0}, {50, 0, 0}, {10, 40, 0}, {20, 10, 30}};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Matrix3d R = expSO3(Eigen::Vector3d::Unit(axis) * kPi);
    const RigidFit fit = fitRigidClosedForm(model, transform(model, R, {1, 2, 3}));
    CHECK(angleDeg(fit.R, R) < 1e-9);
  }
}

TEST_CASE("reflection guard: a mirrored marker set still gives a proper rotation") {
  const std::vector<Eigen::Vector3d> model = {{0, 0, 0}, {60, 0, 0}, {0, 40, 0}, {0, 0, 25}};
  std::vector<Eigen::Vector3d> mirrored;
  for (const auto& p : model) mirrored.emplace_back(p.x(), p.y(), -p.z());
  const RigidFit fit = fitRigidClosedForm(model, mirrored);
  CHECK(fit.R.determinant() == doctest::Approx(1.0));
  CHECK(fit.rms_mm > 5.0);  // a reflection cannot be fitted by a rotation
}

TEST_CASE("weights: a zero-weight outlier has no influence") {
  std::mt19937 rng(7);
  const auto model = test::randomMarkers(rng, 5, 50);
  const Eigen::Matrix3d R = test::randomRotation(rng);
  auto meas = transform(model, R, {5, 6, 7});
  meas[4] += Eigen::Vector3d(30, -20, 10);
  const std::vector<double> w = {1, 2, 1, 0.5, 0};
  const RigidFit fit = fitRigidClosedForm(model, meas, w);
  CHECK(angleDeg(fit.R, R) < 1e-9);
  const RigidFit unweighted = fitRigidClosedForm(model, meas);
  CHECK(angleDeg(unweighted.R, R) > 1.0);
}

TEST_CASE("conditioning flags collinear and near-collinear markers") {
  const std::vector<Eigen::Vector3d> collinear = {{0, 0, 0}, {50, 0, 0}, {120, 0, 0}};
  const std::vector<Eigen::Vector3d> near = {{0, 0, 0}, {50, 0.5, 0}, {120, 0, 0}};
  const std::vector<Eigen::Vector3d> good = {{0, 0, 0}, {80, 0, 0}, {30, 70, 0}};
  CHECK(fitConditioning(collinear) < 1e-6);
  CHECK(fitConditioning(near) < kIllConditionedBelow);
  CHECK(fitConditioning(good) > 0.3);
  const RigidFit fit = fitRigidClosedForm(near, near);
  CHECK(fit.ill_conditioned);
  CHECK_FALSE(fitRigidClosedForm(good, good).ill_conditioned);
}

TEST_CASE("invalid input is rejected, not fitted") {
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  CHECK_FALSE(fitRigidClosedForm(two, two).ok);
  const std::vector<Eigen::Vector3d> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<double> bad_w = {1, -1, 1};
  CHECK_FALSE(fitRigidClosedForm(three, three, bad_w).ok);
  const std::vector<double> zero_w = {0, 0, 0};
  CHECK_FALSE(fitRigidClosedForm(three, three, zero_w).ok);
  const std::vector<Eigen::Vector3d> same = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  CHECK_FALSE(fitRigidClosedForm(same, same).ok);
}

TEST_CASE("Gauss-Newton agrees with the closed form to 1e-9 degrees on noisy well-posed data") {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.15);
  FitOptions gn;
  gn.solver = FitSolver::GaussNewton;
  double worst = 0;
  for (int n = 3; n <= 6; ++n) {
    for (int trial = 0; trial < 300; ++trial) {
      const auto model = test::randomMarkers(rng, n, 60);
      if (fitConditioning(model) < 0.2) continue;
      auto meas = transform(model, test::randomRotation(rng), {0, 0, -1000});
      for (auto& p : meas) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      const RigidFit a = fitRigid(model, meas);
      const RigidFit b = fitRigid(model, meas, {}, gn);
      REQUIRE(b.ok);
      worst = std::max(worst, angleDeg(a.R, b.R));
      CHECK(a.rms_mm == doctest::Approx(b.rms_mm).epsilon(1e-9));
    }
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("closed form reaches the least-squares minimum (no better rotation nearby)") {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.5);
  const auto model = test::randomMarkers(rng, 4, 50);
  auto meas = transform(model, test::randomRotation(rng), {10, 20, 30});
  for (auto& p : meas) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const RigidFit fit = fitRigidClosedForm(model, meas);
  const auto cost = [&](const Eigen::Matrix3d& R) {
    Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < model.size(); ++i) ca += model[i], cb += meas[i];
    const Eigen::Vector3d t = (cb - R * ca) / 4.0;
    double s = 0;
    for (std::size_t i = 0; i < model.size(); ++i) s += (R * model[i] + t - meas[i]).squaredNorm();
    return s;
  };
  const double best = cost(fit.R);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d d = Eigen::Vector3d::Random() * 1e-3;
    CHECK(cost(expSO3(d) * fit.R) >= best - 1e-9);
  }
}
