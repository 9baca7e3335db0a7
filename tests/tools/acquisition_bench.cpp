// romscope_acquisition_bench: the acquisition targets of docs/figures.md, measured end to end
// against the built-in emulator on a pseudo-terminal.
//
// Latency (default mode), 60 Hz: the clock starts right after the driver's read() that returned a
// reply's last byte (TrackerFrame::host_time_ns, taken in ndi::Session::readFrame) and stops
// when the consumer thread holds the frame: it sleeps in AcquisitionThread::waitPop (a semaphore,
// no spinning) and reads the clock right after the pop. Reported as p50/p99/max, with the
// producer's share (read() → just before the enqueue) apart, the acquisition thread's CPU in %
// of one core, and frames, drops and frame-counter gaps.
//   romscope_acquisition_bench [SECONDS=20] [TIME_SCALE=1]
//   TIME_SCALE 10 runs the emulator ten times faster (600 frames/s), the consumer draining at
//   60 Hz of real time as a frame loop does.
//
// Soak: SIM_HOURS of emulated tracking at TIME_SCALE (default 1 h at 30×: 2 minutes), 2 %
// corrupted replies, a disconnect every 5 emulated minutes (3 real seconds of silence each, then
// the driver reconnects), no serial pacing (the line would not carry 1800 replies/s). Every
// frame the tracker produced (its frame counter's span) must be accounted for: received by the
// consumer, dropped by the queue, or counted as missed (skipped within a link: the driver;
// missed while the link was down: the acquisition thread, from the frame counter across each
// reconnect). Exit 1 when the identity fails. RSS at the start and end of tracking, and peak.
//   romscope_acquisition_bench soak [SIM_HOURS=1] [TIME_SCALE=30]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/session_source.h"
#include "core/sim/polaris_emulator.h"
#include "rss_kb.h"
#include "support/wait_until.h"

namespace {

using namespace romscope;

double pct(const std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void waitTracking(const AcquisitionThread& acq) {
  if (!test::waitUntil([&] { return acq.state() == AcquisitionState::Tracking; }))
    throw std::runtime_error("the emulator never started tracking (10 s)");
}

int latency(double seconds, double scale) {
  sim::EmulatorConfig cfg;
  cfg.time_scale = scale;
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  sc.rate_hz = static_cast<int>(60 * scale);
  AcquisitionThread acq([sc] { return std::make_unique<SessionSource>(sc); });
  acq.start();
  waitTracking(acq);
  const double cpu0 = acq.cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> consumer_us, queued_us;
  std::uint32_t last = 0;
  long gaps = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(seconds)) {
    TrackerFrame f;
    if (scale > 1) {
      // accelerated: drain like a 60 Hz frame loop, everything queued at once (the sleep is the
      // frame loop being measured, not a wait for an event)
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
      while (acq.tryPop(&f)) {
        if (last != 0 && f.device_frame != last + 1) ++gaps;
        last = f.device_frame;
        queued_us.push_back(static_cast<double>(f.queued_ns - f.host_time_ns) * 1e-3);
      }
      continue;
    }
    if (!acq.waitPop(&f, 100'000)) {
      continue;
    }
    const std::int64_t held = steadyNowNs();  // the consumer holds the frame
    consumer_us.push_back(static_cast<double>(held - f.host_time_ns) * 1e-3);
    queued_us.push_back(static_cast<double>(f.queued_ns - f.host_time_ns) * 1e-3);
    if (last != 0 && f.device_frame != last + 1) ++gaps;
    last = f.device_frame;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = acq.cpuSeconds() - cpu0;
  acq.stop();
  server->stop();
  std::sort(consumer_us.begin(), consumer_us.end());
  std::sort(queued_us.begin(), queued_us.end());
  const AcquisitionCounters c = acq.counters();
  std::printf("{\"seconds\": %.1f, \"frames\": %zu, \"rate_hz\": %.2f, \"frame_gaps\": %ld, ", wall,
              queued_us.size(), static_cast<double>(queued_us.size()) / wall, gaps);
  std::printf("\"dropped\": %llu, \"crc_errors\": %llu, ",
              static_cast<unsigned long long>(c.dropped),
              static_cast<unsigned long long>(c.crc_errors));
  std::printf("\"read_to_consumer_us_p50\": %.1f, \"read_to_consumer_us_p99\": %.1f, ",
              pct(consumer_us, 0.5), pct(consumer_us, 0.99));
  std::printf("\"read_to_consumer_us_max\": %.1f, ",
              consumer_us.empty() ? 0.0 : consumer_us.back());
  std::printf("\"read_to_queue_us_p50\": %.1f, \"read_to_queue_us_p99\": %.1f, ",
              pct(queued_us, 0.5), pct(queued_us, 0.99));
  std::printf("\"read_to_queue_us_max\": %.1f, \"acquisition_cpu_percent\": %.3f}\n",
              queued_us.empty() ? 0.0 : queued_us.back(), 100.0 * cpu / wall);
  return 0;
}

struct SoakTally {
  std::uint64_t received = 0;
  std::uint32_t first = 0, last = 0;
  std::uint64_t gap_frames = 0;  // frame-counter steps beyond one between received frames
  std::uint64_t counter_went_back = 0;
};

int soak(double hours, double scale) {
  sim::EmulatorConfig cfg;
  cfg.time_scale = scale;
  cfg.pace_serial_output = false;
  cfg.faults.corrupt_reply_probability = 0.02;
  cfg.faults.disconnect_after_s = 300;  // every 5 emulated minutes
  // 3 s of silence in real time (3 × TIME_SCALE emulated): the driver gives a link up after 2 s
  // of unanswered polls in real time, so a shorter silence would not make it reconnect
  cfg.faults.link_down_s = 3.0 * scale;
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  sc.rate_hz = static_cast<int>(60 * scale);
  AcquisitionThread acq([sc] { return std::make_unique<SessionSource>(sc); });
  acq.start();
  waitTracking(acq);
  const long rss_start = rssKb();
  long rss_peak = rss_start;
  const double wall_s = hours * 3600 / scale;
  const auto t0 = std::chrono::steady_clock::now();
  SoakTally t;
  TrackerFrame f;
  int polls = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(wall_s)) {
    if (!acq.waitPop(&f, 100'000)) continue;
    if (t.received++ == 0) t.first = f.device_frame;
    if (t.received > 1 && f.device_frame <= t.last) ++t.counter_went_back;
    if (t.received > 1 && f.device_frame > t.last + 1) t.gap_frames += f.device_frame - t.last - 1;
    t.last = f.device_frame;
    if (++polls % 4096 == 0) rss_peak = std::max(rss_peak, rssKb());
  }
  acq.stop();
  while (acq.tryPop(&f)) {  // what was queued when it stopped still counts as received
    ++t.received;
    if (f.device_frame > t.last + 1) t.gap_frames += f.device_frame - t.last - 1;
    t.last = f.device_frame;
  }
  const long rss_end = rssKb();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  server->stop();
  const AcquisitionCounters c = acq.counters();
  const sim::EmulatorCounters e = server->counters();
  const std::uint64_t expected = t.last - t.first + 1;  // 60 Hz counter, 60 Hz illuminator
  // the identity the product must keep: every frame the tracker made is received, dropped by
  // the queue, or counted as missed (within a link by the driver, across a reconnect by the
  // acquisition thread); the consumer's own frame-counter gaps must equal dropped + missed
  const auto unaccounted = static_cast<long long>(expected) -
                           static_cast<long long>(t.received + c.dropped + c.missed_frames);
  std::printf("{\"emulated_hours\": %.2f, \"wall_s\": %.1f, \"frames_expected\": %llu, ",
              wall * scale / 3600, wall, static_cast<unsigned long long>(expected));
  std::printf("\"frames_received\": %llu, \"queued\": %llu, \"dropped\": %llu, ",
              static_cast<unsigned long long>(t.received),
              static_cast<unsigned long long>(c.frames),
              static_cast<unsigned long long>(c.dropped));
  std::printf("\"missed_counted\": %llu, \"gaps_seen_by_consumer\": %llu, ",
              static_cast<unsigned long long>(c.missed_frames),
              static_cast<unsigned long long>(t.gap_frames));
  std::printf("\"unaccounted\": %lld, \"counter_went_back\": %llu, ", unaccounted,
              static_cast<unsigned long long>(t.counter_went_back));
  std::printf("\"crc_errors\": %llu, \"timeouts\": %llu, \"resyncs\": %llu, ",
              static_cast<unsigned long long>(c.crc_errors),
              static_cast<unsigned long long>(c.timeouts),
              static_cast<unsigned long long>(c.resyncs));
  std::printf("\"reconnects\": %llu, \"emulator_disconnects\": %llu, ",
              static_cast<unsigned long long>(c.reconnects),
              static_cast<unsigned long long>(e.disconnects));
  std::printf("\"emulator_corrupted\": %llu, \"tx_fallbacks\": %llu, ",
              static_cast<unsigned long long>(e.corrupted),
              static_cast<unsigned long long>(c.tx_fallbacks));
  std::printf("\"rss_start_kb\": %ld, \"rss_end_kb\": %ld, \"rss_peak_kb\": %ld}\n", rss_start,
              rss_end, rss_peak);
  const bool ok = unaccounted == 0 && t.received == c.frames && t.counter_went_back == 0 &&
                  t.gap_frames == c.dropped + c.missed_frames && c.reconnects == e.disconnects;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "soak") == 0)
    return soak(argc > 2 ? std::atof(argv[2]) : 1.0, argc > 3 ? std::atof(argv[3]) : 30.0);
  return latency(argc > 1 ? std::atof(argv[1]) : 20.0, argc > 2 ? std::atof(argv[2]) : 1.0);
}
