// C3D throughput in memory (no file I/O): 40 markers × 20,000 frames of float data (12.8 MB),
// read (targets: ≥ 200 MB/s) and written (≥ 100 MB/s); bytes are the C3D file's.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "core/io/c3d.h"

namespace {

constexpr std::size_t kMarkers = 40;
constexpr std::size_t kFrames = 20000;

romscope::TrcData makeData() {
  romscope::TrcData d;
  d.data_rate_hz = d.camera_rate_hz = 200.0;
  for (std::size_t m = 0; m < kMarkers; ++m) d.labels.push_back("marker_" + std::to_string(m));
  d.coords_mm.reserve(kFrames * kMarkers * 3);
  for (std::size_t f = 0; f < kFrames; ++f) {
    const double t = static_cast<double>(f) / d.data_rate_hz;
    d.frame_numbers.push_back(static_cast<long>(f + 1));
    d.times_s.push_back(t);
    for (std::size_t m = 0; m < kMarkers; ++m) {
      const bool gap = (f + m) % 97 == 0;
      const double phase = 0.3 * static_cast<double>(m);
      d.coords_mm.push_back(gap ? std::nan("") : 250.0 * std::cos(t + phase) - 100.0);
      d.coords_mm.push_back(gap ? std::nan("") : -1200.0 + 180.0 * std::sin(1.3 * t + phase));
      d.coords_mm.push_back(gap ? std::nan("") : 900.0 + 40.0 * std::sin(0.4 * t));
    }
  }
  return d;
}

void BM_C3dRead(benchmark::State& state) {
  const std::string bytes = romscope::formatC3d(makeData(), "bench.c3d");
  for (auto _ : state) {
    romscope::TrcData d = romscope::parseC3d(bytes, "bench.c3d");
    benchmark::DoNotOptimize(d.coords_mm.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(bytes.size()));
  state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
}

void BM_C3dWrite(benchmark::State& state) {
  const romscope::TrcData d = makeData();
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = romscope::formatC3d(d, "bench.c3d");
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(size));
  state.counters["file_MB"] = static_cast<double>(size) / 1e6;
}

}  // namespace

BENCHMARK(BM_C3dRead)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_C3dWrite)->Unit(benchmark::kMillisecond);
