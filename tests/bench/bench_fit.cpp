// Rigid-fit benchmarks: romscope's closed form, Eigen::umeyama and the Gauss–Newton solver on the
// same data (argument = marker count). Each run first checks that the three agree.
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"

namespace {

struct FitData {
  std::vector<std::vector<Eigen::Vector3d>> model, measured;
  std::vector<Eigen::Matrix3Xd> model_m, measured_m;  // the same points for umeyama
};

const FitData& data(int n) {
  static std::vector<FitData> cache(9);
  FitData& d = cache[static_cast<std::size_t>(n)];
  if (!d.model.empty()) return d;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-60, 60);
  std::normal_distribution<double> g(0, 0.15), q(0, 1);
  for (int k = 0; k < 256; ++k) {
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(q(rng), q(rng), q(rng), q(rng)).normalized().matrix();
    std::vector<Eigen::Vector3d> a, b;
    Eigen::Matrix3Xd am(3, n), bm(3, n);
    for (int i = 0; i < n; ++i) {
      a.emplace_back(u(rng), u(rng), u(rng));
      b.push_back(R * a.back() + Eigen::Vector3d(10, -200, -1500) +
                  Eigen::Vector3d(g(rng), g(rng), g(rng)));
      am.col(i) = a.back();
      bm.col(i) = b.back();
    }
    d.model.push_back(a);
    d.measured.push_back(b);
    d.model_m.push_back(am);
    d.measured_m.push_back(bm);
  }
  // equal result: all three solvers give the same rotation
  romscope::FitOptions gn;
  gn.solver = romscope::FitSolver::GaussNewton;
  for (std::size_t k = 0; k < d.model.size(); ++k) {
    const auto a = romscope::fitRigid(d.model[k], d.measured[k]);
    const auto b = romscope::fitRigid(d.model[k], d.measured[k], {}, gn);
    const Eigen::Matrix4d T = Eigen::umeyama(d.model_m[k], d.measured_m[k], false);
    const Eigen::Matrix3d Ru = T.topLeftCorner<3, 3>();
    if (romscope::rotationAngleBetween(a.R, Ru) > 1e-9 ||
        romscope::rotationAngleBetween(a.R, b.R) > 1e-9)
      throw std::runtime_error("solvers disagree");
  }
  return d;
}

void BM_Fit_romscope(benchmark::State& state) {
  const FitData& d = data(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    auto fit = romscope::fitRigidClosedForm(d.model[k], d.measured[k]);
    benchmark::DoNotOptimize(fit);
    k = (k + 1) & 255;
  }
}

void BM_Fit_umeyama(benchmark::State& state) {
  const FitData& d = data(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::Matrix4d T = Eigen::umeyama(d.model_m[k], d.measured_m[k], false);
    benchmark::DoNotOptimize(T);
    k = (k + 1) & 255;
  }
}

void BM_Fit_gauss_newton(benchmark::State& state) {
  const FitData& d = data(static_cast<int>(state.range(0)));
  romscope::FitOptions gn;
  gn.solver = romscope::FitSolver::GaussNewton;
  std::size_t k = 0;
  for (auto _ : state) {
    auto fit = romscope::fitRigid(d.model[k], d.measured[k], {}, gn);
    benchmark::DoNotOptimize(fit);
    k = (k + 1) & 255;
  }
}

}  // namespace

BENCHMARK(BM_Fit_romscope)->Arg(3)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK(BM_Fit_umeyama)->Arg(3)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK(BM_Fit_gauss_newton)->Arg(3)->Arg(4)->Arg(6)->Arg(8);
