// TRC parsing throughput: 6 markers × 10,000 frames, in memory (no file I/O).
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "core/io/trc.h"

namespace {

std::string makeTrcText(std::size_t markers, std::size_t frames) {
  romscope::TrcData d;
  d.data_rate_hz = 60.0;
  d.camera_rate_hz = 60.0;
  for (std::size_t m = 0; m < markers; ++m) {
    d.labels.push_back((m < 3 ? "distal_" : "proximal_") + std::to_string(m % 3 + 1));
  }
  d.frame_numbers.reserve(frames);
  d.times_s.reserve(frames);
  d.coords_mm.reserve(frames * markers * 3);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / d.data_rate_hz;
    d.frame_numbers.push_back(static_cast<long>(f + 1));
    d.times_s.push_back(t);
    for (std::size_t m = 0; m < markers; ++m) {
      const double phase = 0.7 * static_cast<double>(m);
      d.coords_mm.push_back(250.0 * std::cos(t + phase) - 100.0);
      d.coords_mm.push_back(-1200.0 + 180.0 * std::sin(1.3 * t + phase));
      d.coords_mm.push_back(-1850.0 + 40.0 * std::sin(0.4 * t) + 10.0 * static_cast<double>(m));
    }
  }
  return romscope::formatTrc(d, "bench.trc");
}

void BM_TrcParse(benchmark::State& state) {
  constexpr std::size_t kMarkers = 6;
  constexpr std::size_t kFrames = 10000;
  const std::string text = makeTrcText(kMarkers, kFrames);
  for (auto _ : state) {
    romscope::TrcData d = romscope::parseTrc(text, "bench.trc");
    benchmark::DoNotOptimize(d.coords_mm.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kFrames));
  state.counters["text_MB"] = static_cast<double>(text.size()) / 1e6;
}

}  // namespace

BENCHMARK(BM_TrcParse)->Unit(benchmark::kMillisecond);
