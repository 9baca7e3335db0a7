// Stray labeling benchmarks: two 4-marker carriers, strays shuffled with 0.15 mm noise per axis.
//  BM_Label_strays/N: steady state (continuity from the previous frame), N strays per frame
//  BM_Label_cold/N:   the labeler is reset every frame (full search each time)
// N = 8 is the two carriers alone; N = 50 adds 42 phantom strays around them.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/tracking/labeling.h"

namespace {

using Eigen::Vector3d;
using romscope::CarrierDefinition;
using romscope::StrayLabeler;

std::vector<CarrierDefinition> carriers() {
  // asymmetric (checkCarrierDefinition is silent), distances of the two well apart
  return {{"distal", {{0, 0, 0}, {110, 0, 0}, {-10, 65, 0}, {-35, 75, 30}}},
          {"proximal", {{0, 0, 0}, {50, 0, 0}, {60, 75, 0}, {-35, 105, 65}}}};
}

// A periodic motion (so that wrapping from the last frame to the first is continuous too).
std::vector<std::vector<Vector3d>> makeFrames(int stray_count, int frames) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 0.15);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  const auto defs = carriers();
  const Vector3d centre[2] = {{-120, 0, -1200}, {120, 40, -1150}};
  std::vector<Vector3d> phantoms;
  for (int k = 8; k < stray_count; ++k) phantoms.emplace_back(u(rng), u(rng), -1200 + u(rng));
  std::vector<std::vector<Vector3d>> out;
  for (int f = 0; f < frames; ++f) {
    const double phase = 2 * std::numbers::pi * f / frames;
    std::vector<Vector3d> strays;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.6 * std::sin(phase + c), Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.4 * std::cos(phase), Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(0.3 + c, Vector3d::UnitY()))
                                    .toRotationMatrix();
      const Vector3d t = centre[c] + Vector3d(40 * std::sin(phase), 30 * std::cos(2 * phase), 0);
      for (const auto& m : defs[static_cast<std::size_t>(c)].markers_mm)
        strays.push_back(R * m + t + Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    for (const auto& p : phantoms)
      strays.push_back(p + Vector3d(noise(rng), noise(rng), noise(rng)));
    std::shuffle(strays.begin(), strays.end(), rng);
    out.push_back(std::move(strays));
  }
  return out;
}

void run(benchmark::State& state, bool cold) {
  const int n = static_cast<int>(state.range(0));
  const auto frames = makeFrames(n, 256);
  StrayLabeler labeler(carriers());
  std::size_t k = 0;
  int valid = 0, continuity = 0, labeled = 0;
  for (auto _ : state) {
    if (cold) labeler.reset();
    const auto r = labeler.label(frames[k]);
    benchmark::DoNotOptimize(r);
    valid += (r.carriers[0].valid ? 1 : 0) + (r.carriers[1].valid ? 1 : 0);
    continuity += r.carriers[0].from_continuity ? 1 : 0;
    ++labeled;
    k = (k + 1) % frames.size();
  }
  state.counters["valid_per_frame"] = labeled ? double(valid) / labeled : 0.0;
  state.counters["continuity_share"] = labeled ? double(continuity) / labeled : 0.0;
  state.SetItemsProcessed(state.iterations());
}

void BM_Label_strays(benchmark::State& state) {
  run(state, false);
}
void BM_Label_cold(benchmark::State& state) {
  run(state, true);
}

}  // namespace

BENCHMARK(BM_Label_strays)->Arg(8)->Arg(50);
BENCHMARK(BM_Label_cold)->Arg(8)->Arg(50);
