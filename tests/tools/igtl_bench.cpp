// romscope_igtl_bench: the streaming targets of issue 11, over loopback sockets.
//  - frame → bytes on the socket: from publish() being called with a frame (packing included) to
//    each client having read the frame's last byte, p50/p99/max over every frame and client;
//  - what publish() itself costs the frame loop, p50/p99/max;
//  - with STALLED N, N more clients connect and never read: their drops are counted, and the
//    reading clients' figures should not move;
//  - the producer's own wake-up lateness (sleep_until overshoot): the machine's scheduling floor,
//    which bounds every latency above on a loaded machine.
// Usage: romscope_igtl_bench [SECONDS=10] [RATE_HZ=400] [CLIENTS=4] [STALLED=0]
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <thread>
#include <vector>

#include "core/stream/igtl_server.h"
#include "tests/core/stream/igtl_fixture.h"
#include "tests/core/stream/igtl_test_client.h"

using namespace romscope;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

struct ProducerTimes {
  std::vector<double> publish_us;      // what publish() took
  std::vector<double> publish_cpu_us;  // of which on the CPU (the rest: waiting for one)
  std::vector<double> overshoot_us;    // how late the producer woke for each frame
};

// The frame loop: one frame per tick at rate_hz, its publish time kept in made[i].
ProducerTimes produce(IgtlServer& server, double rate_hz,
                      std::vector<std::atomic<std::int64_t>>* made) {
  ProducerTimes t;
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_hz));
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t i = 0; i < made->size(); ++i) {
    std::this_thread::sleep_until(next);
    t.overshoot_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - next).count());
    next += period;
    IgtlFrame f = test::syntheticFrame(i, rate_hz);
    f.made_ns = steadyNowNs();
    (*made)[i].store(f.made_ns);
    const double cpu0 = threadCpuUs();
    server.publish(f);
    t.publish_cpu_us.push_back(threadCpuUs() - cpu0);
    t.publish_us.push_back(static_cast<double>(steadyNowNs() - f.made_ns) * 1e-3);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const double rate = argc > 2 ? std::atof(argv[2]) : 400.0;
  const int clients = argc > 3 ? std::atoi(argv[3]) : 4;
  const int stalled = argc > 4 ? std::atoi(argv[4]) : 0;
  const auto frames = static_cast<std::uint32_t>(seconds * rate);
  IgtlServerOptions options = test::loopbackAnyPort();
  options.send_buffer_bytes = 65536;  // a stalled client fills its socket within a second
  IgtlServer server(options);
  std::vector<std::atomic<std::int64_t>> made(frames);
  const std::uint64_t base = test::syntheticFrame(0, rate).timestamp_ns;
  const double period_ns = 1e9 / rate;

  std::vector<std::unique_ptr<test::TestClient>> sockets;
  for (int c = 0; c < clients + stalled; ++c)
    sockets.push_back(std::make_unique<test::TestClient>(server.port(), c >= clients ? 4096 : 0));
  if (!test::waitUntil([&] {
        return server.stats().clients.size() == static_cast<std::size_t>(clients + stalled);
      })) {
    std::fprintf(stderr, "romscope_igtl_bench: clients did not connect\n");
    return 1;
  }
  // each reading client: the latency of a frame is known when its last message (Angle3) is read
  std::vector<std::vector<double>> latency_us(static_cast<std::size_t>(clients));
  std::vector<std::thread> readers;
  for (int c = 0; c < clients; ++c)
    readers.emplace_back([&, c] {
      auto& out = latency_us[static_cast<std::size_t>(c)];
      out.reserve(frames);
      while (out.size() < frames) {
        const auto r = sockets[static_cast<std::size_t>(c)]->read(2000);
        if (!r) break;
        if (r->header.name != "Angle3") continue;
        const double t = static_cast<double>(igtlTimestampToNs(r->header.timestamp) - base);
        const auto i = static_cast<std::size_t>(t / period_ns + 0.5);
        if (i < made.size())
          out.push_back(static_cast<double>(r->received_ns - made[i].load()) * 1e-3);
      }
    });

  const ProducerTimes producer = produce(server, rate, &made);
  for (auto& t : readers) t.join();

  std::vector<double> all;
  for (const auto& v : latency_us) all.insert(all.end(), v.begin(), v.end());
  const IgtlServerStats s = server.stats();
  std::uint64_t reading_drops = 0, stalled_drops = 0;
  for (std::size_t k = 0; k < s.clients.size(); ++k)
    (s.clients[k].id <= clients ? reading_drops : stalled_drops) += s.clients[k].dropped;
  std::printf("igtl stream: %u frames at %.0f Hz, %d reading clients, %d stalled\n", frames, rate,
              clients, stalled);
  std::printf("  frame -> read by client (us): p50 %.0f  p99 %.0f  max %.0f  (%zu samples)\n",
              percentile(all, 0.5), percentile(all, 0.99), percentile(all, 1.0), all.size());
  std::printf("  publish() on the frame loop (us): p50 %.1f  p99 %.1f  max %.1f\n",
              percentile(producer.publish_us, 0.5), percentile(producer.publish_us, 0.99),
              percentile(producer.publish_us, 1.0));
  std::printf("  publish() CPU time (us): p50 %.1f  p99 %.1f\n",
              percentile(producer.publish_cpu_us, 0.5), percentile(producer.publish_cpu_us, 0.99));
  std::printf("  the machine: wake-up lateness of the producer (us): p50 %.0f  p99 %.0f\n",
              percentile(producer.overshoot_us, 0.5), percentile(producer.overshoot_us, 0.99));
  std::printf("  drops: reading clients %llu, stalled clients %llu\n",
              static_cast<unsigned long long>(reading_drops),
              static_cast<unsigned long long>(stalled_drops));
  return all.size() == static_cast<std::size_t>(clients) * frames ? 0 : 1;
}
