// A client that stops reading: the acquisition thread and the frame loop never wait for it (0
// drops upstream), the reading client gets every frame, the stalled one's drops are counted.
#include <algorithm>

#include <doctest/doctest.h>

#include "core/acquisition/acquisition.h"
#include "tests/core/stream/igtl_fixture.h"
#include "tests/core/stream/igtl_test_client.h"

using namespace romscope;
using namespace romscope::test;

namespace {

// A tracker at 400 Hz that never fails.
class Source400Hz : public FrameSource {
 public:
  void open() override { next_ = std::chrono::steady_clock::now(); }
  bool poll(TrackerFrame* frame) override {
    std::this_thread::sleep_until(next_);
    next_ += std::chrono::microseconds(2500);
    frame->device_frame = ++count_;
    frame->host_time_ns = steadyNowNs();
    return true;
  }
  void close() override {}
  std::string describe() const override { return "400 Hz test source"; }
  void sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                      std::uint64_t* resyncs) const override {
    *crc = *timeouts = *resyncs = 0;
  }

 private:
  std::chrono::steady_clock::time_point next_;
  std::uint32_t count_ = 0;
};

}  // namespace

TEST_CASE("a stalled client costs acquisition nothing; its drops are counted") {
  IgtlServerOptions options = loopbackAnyPort();
  options.queue_frames = 400;        // one second: the reading client never needs more
  options.send_buffer_bytes = 4096;  // the stalled client's socket fills after a few frames
  IgtlServer server(options);
  TestClient reading(server.port());
  TestClient stalled(server.port(), 4096);  // connects, then never reads
  REQUIRE(waitUntil([&] { return server.stats().clients.size() == 2; }));

  std::atomic<std::uint64_t> received{0};
  std::atomic<bool> all_crc_ok{true};
  constexpr std::uint32_t kFrames = 1200;  // 3 s
  std::thread reader([&] {
    while (received.load() < kFrames * 6) {
      const auto r = reading.read(5000);
      if (!r) break;
      received.fetch_add(1);
      if (!r->crc_ok) all_crc_ok = false;
    }
  });

  AcquisitionThread acquisition([] { return std::make_unique<Source400Hz>(); });
  acquisition.start();
  std::uint32_t streamed = 0;
  std::int64_t worst_publish_ns = 0;
  while (streamed < kFrames) {
    TrackerFrame f;
    if (!acquisition.waitPop(&f, 100000)) continue;
    IgtlFrame frame = syntheticFrame(streamed);
    const std::int64_t t0 = steadyNowNs();
    server.publish(frame);
    worst_publish_ns = std::max(worst_publish_ns, steadyNowNs() - t0);
    ++streamed;
  }
  const AcquisitionCounters counters = acquisition.counters();
  acquisition.stop();
  reader.join();
  CHECK(received.load() == kFrames * 6);
  const IgtlServerStats s = server.stats();

  CHECK(counters.dropped == 0);  // upstream: the acquisition queue never overflowed
  CHECK(all_crc_ok.load());
  REQUIRE(s.clients.size() == 2);
  std::uint64_t dropped_total = 0, sent_total = 0;
  for (const auto& c : s.clients) {
    dropped_total += c.dropped;
    sent_total += c.frames_sent;
  }
  // the reading client: every frame; the stalled one: its queue full, the rest dropped
  CHECK(std::any_of(s.clients.begin(), s.clients.end(), [](const IgtlClientStats& c) {
    return c.frames_sent == kFrames && c.dropped == 0;
  }));
  CHECK(std::any_of(s.clients.begin(), s.clients.end(), [](const IgtlClientStats& c) {
    return c.dropped > 0 && c.frames_sent + c.dropped + c.queued + 1 >= kFrames;
  }));
  CHECK(s.dropped == dropped_total);
  MESSAGE("worst publish() with a stalled client: " << worst_publish_ns / 1000
                                                    << " µs; stalled "
                                                       "client sent "
                                                    << sent_total - kFrames << ", dropped "
                                                    << dropped_total);
  CHECK(worst_publish_ns < 50'000'000);  // never a blocked write (a generous bound for TSan)
}
