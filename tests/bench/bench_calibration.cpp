// Functional-calibration benchmarks (argument = frames; 1800 = a 30 s trial at 60 Hz): SCoRE on
// circles of the limb, SARA on a hinge, pivot calibration on a cone. The poses carry a little
// noise so that the solvers do their full work; each data set is checked to solve once first.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/calibration/functional.h"
#include "core/calibration/pivot.h"
#include "core/geometry/rotation.h"

namespace {

using romscope::expSO3;
using romscope::kPi;
using romscope::kRadPerDeg;
using romscope::PoseSample;

struct Trial {
  std::vector<PoseSample> proximal, distal;
};

// hinge = false: circles (±22.5° about two axes); true: 0–45° flexion about one axis.
Trial joint(int frames, bool hinge) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  const Eigen::Vector3d cp(60, -140, 80), cd(-30, 260, -40);
  Trial tr;
  for (int i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i) / (frames - 1), phi = 2 * kPi * 3 * t;
    const double a = 22.5 * kRadPerDeg;
    const Eigen::Vector3d w = hinge ? Eigen::Vector3d(a * (1 - std::cos(phi)), 0, 0)
                                    : Eigen::Vector3d(a * std::cos(phi), a * std::sin(phi), 0);
    PoseSample p{expSO3(Eigen::Vector3d(0.1 * std::sin(phi), 0.2, 0.1 * t)),
                 Eigen::Vector3d(40 * t, 10, -1500)};
    PoseSample d;
    d.R = p.R * expSO3(w) * expSO3(0.002 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    d.o_mm = p.R * cp + p.o_mm - d.R * cd + 0.2 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    tr.proximal.push_back(p);
    tr.distal.push_back(d);
  }
  return tr;
}

std::vector<PoseSample> pivot(int frames) {
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1);
  std::vector<PoseSample> poses;
  for (int i = 0; i < frames; ++i) {
    const double phi = 2 * kPi * 4 * i / (frames - 1.0), a = 25 * kRadPerDeg;
    PoseSample p;
    p.R = expSO3(Eigen::Vector3d(a * std::cos(phi), a * std::sin(phi), 0.5 * std::sin(3 * phi)));
    p.o_mm = Eigen::Vector3d(100, 50, -1400) - p.R * Eigen::Vector3d(3, -2, -90) +
             0.15 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    poses.push_back(p);
  }
  return poses;
}

void BM_Calibrate_score(benchmark::State& state) {
  const Trial tr = joint(static_cast<int>(state.range(0)), false);
  romscope::solveScore(tr.proximal, tr.distal);  // throws if the data set were refused
  for (auto _ : state) {
    auto r = romscope::solveScore(tr.proximal, tr.distal);
    benchmark::DoNotOptimize(r);
  }
}

void BM_Calibrate_sara(benchmark::State& state) {
  const Trial tr = joint(static_cast<int>(state.range(0)), true);
  romscope::solveSara(tr.proximal, tr.distal);
  for (auto _ : state) {
    auto r = romscope::solveSara(tr.proximal, tr.distal);
    benchmark::DoNotOptimize(r);
  }
}

void BM_Calibrate_pivot(benchmark::State& state) {
  const std::vector<PoseSample> poses = pivot(static_cast<int>(state.range(0)));
  romscope::solvePivot(poses);
  for (auto _ : state) {
    auto r = romscope::solvePivot(poses);
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

BENCHMARK(BM_Calibrate_score)->Arg(600)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Calibrate_sara)->Arg(600)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Calibrate_pivot)->Arg(600)->Arg(1800)->Unit(benchmark::kMillisecond);
