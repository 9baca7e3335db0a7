// romscope_acquisition_bench: the acquisition targets of README, measured end to end against the
// built-in emulator on a pseudo-terminal at 60 Hz:
//  - latency from the last byte of a BX reply to the frame being available to the consumer
//    (the consumer spins on the queue, so this is the producer's share), p50/p99/max;
//  - CPU of the acquisition thread in % of one core;
//  - frames, drops and duplicates over the run.
// Usage: romscope_acquisition_bench [SECONDS=20] [TIME_SCALE=1]
//   TIME_SCALE 10 runs the emulator ten times faster (600 frames/s): 60 s = a 10-minute session,
//   with the consumer draining at 60 Hz of real time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/session_source.h"
#include "core/sim/polaris_emulator.h"

int main(int argc, char** argv) {
  using namespace romscope;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  const double scale = argc > 2 ? std::atof(argv[2]) : 1.0;
  sim::EmulatorConfig cfg;
  cfg.time_scale = scale;
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  sc.rate_hz = static_cast<int>(60 * scale);
  AcquisitionThread acq([sc] { return std::make_unique<SessionSource>(sc); });
  acq.start();
  while (acq.state() != AcquisitionState::Tracking)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const double cpu0 = acq.cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> latency_us, queued_us;
  std::uint32_t last = 0;
  long gaps = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(seconds)) {
    TrackerFrame f;
    if (acq.tryPop(&f)) {
      const auto now = std::chrono::steady_clock::now().time_since_epoch();
      queued_us.push_back(static_cast<double>(f.queued_ns - f.host_time_ns) * 1e-3);
      latency_us.push_back(
          static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count() -
                              f.host_time_ns) *
          1e-3);
      if (last != 0 && f.device_frame != last + 1) ++gaps;
      last = f.device_frame;
    } else if (scale > 1) {
      // accelerated soak: drain like a 60 Hz frame loop, everything queued at once
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
    } else {
      std::this_thread::yield();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = acq.cpuSeconds() - cpu0;
  acq.stop();
  server->stop();
  std::sort(latency_us.begin(), latency_us.end());
  std::sort(queued_us.begin(), queued_us.end());
  const auto pct = [](const std::vector<double>& v, double p) {
    if (v.empty()) return 0.0;
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
  };
  const AcquisitionCounters c = acq.counters();
  std::printf(
      "{\"seconds\": %.1f, \"frames\": %zu, \"rate_hz\": %.2f, \"frame_gaps\": %ld, \"dropped\": "
      "%llu, ",
      wall, latency_us.size(), static_cast<double>(latency_us.size()) / wall, gaps,
      static_cast<unsigned long long>(c.dropped));
  std::printf(
      "\"crc_errors\": %llu, \"reply_to_queue_us_p50\": %.1f, \"reply_to_queue_us_p99\": %.1f, ",
      static_cast<unsigned long long>(c.crc_errors), pct(queued_us, 0.5), pct(queued_us, 0.99));
  std::printf(
      "\"reply_to_queue_us_max\": %.1f, \"reply_to_consumer_us_p50\": %.1f, "
      "\"reply_to_consumer_us_p99\": %.1f, ",
      queued_us.empty() ? 0.0 : queued_us.back(), pct(latency_us, 0.5), pct(latency_us, 0.99));
  std::printf("\"acquisition_cpu_percent\": %.3f}\n", 100.0 * cpu / wall);
  return 0;
}
