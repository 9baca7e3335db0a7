// Tests core/acquisition/acquisition.cpp: the producer never blocks, drops are counted, lost
// links reconnect with backoff, events travel on their own channel. Run under ThreadSanitizer too.
#include "core/acquisition/acquisition.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "core/acquisition/recording_source.h"
#include "support/wait_until.h"

using namespace romscope;
using namespace std::chrono_literals;

namespace {

// The backoffs the thread waited, in order (AcquisitionOptions::on_backoff, on its thread).
struct BackoffLog {
  mutable std::mutex mutex;
  std::vector<double> waits;
  std::function<void(double)> recorder() {
    return [this](double s) {
      std::lock_guard lock(mutex);
      waits.push_back(s);
    };
  }
  std::vector<double> snapshot() const {
    std::lock_guard lock(mutex);
    return waits;
  }
};

// A source producing frames at a fixed rate; optionally fails after some frames or at open.
struct TestSource : FrameSource {
  double rate_hz = 400;
  int fail_after = -1;  // throw (link lost) after this many frames
  int limit = -1;       // finish after this many frames
  std::atomic<int>* opens = nullptr;
  std::atomic<std::int64_t>* slowest_poll_ns = nullptr;
  bool fail_open = false;
  int produced = 0;
  std::uint32_t frame_no = 0;
  std::chrono::steady_clock::time_point next = std::chrono::steady_clock::now();

  void open() override {
    if (opens) ++*opens;
    if (fail_open) throw std::runtime_error("no device");
  }
  bool poll(TrackerFrame* f) override {
    if (limit >= 0 && produced >= limit) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now < next) return false;
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / rate_hz));
    if (fail_after >= 0 && produced >= fail_after) throw std::runtime_error("cable pulled");
    ++produced;
    f->device_frame = ++frame_no;
    f->host_time_ns = now.time_since_epoch().count();
    return true;
  }
  bool finished() const override { return limit >= 0 && produced >= limit; }
  void close() override {}
  std::string describe() const override { return "test source"; }
  void sourceCounters(std::uint64_t* c, std::uint64_t* t, std::uint64_t* r) const override {
    *c = 2;
    *t = 1;
    *r = 0;
  }
};

}  // namespace

TEST_CASE("400 Hz producer, stalled consumer: the queue fills, drops are counted, nothing blocks") {
  AcquisitionOptions opt;
  opt.queue_capacity = 64;
  AcquisitionThread acq(
      [] {
        auto s = std::make_unique<TestSource>();
        s->limit = 400;  // one second
        return s;
      },
      opt);
  acq.start();
  // consumer stalls: read nothing until the producer is done. A producer that waited for room
  // would never finish (the queue holds 64–256 of the 400 frames), so this wait would fail.
  CHECK(test::waitUntil([&] { return acq.state() == AcquisitionState::Finished; }));
  const AcquisitionCounters c = acq.counters();
  CHECK(c.frames + c.dropped == 400);
  CHECK(c.dropped > 200);  // the queue holds at least its capacity (rounded up to its block size)
  CHECK(c.frames <= 256);
  CHECK(c.frames >= 64);
  CHECK(c.crc_errors == 2);
  // the queued frames are the first ones, in order
  TrackerFrame f;
  std::uint32_t expected = 1;
  std::uint64_t popped = 0;
  while (acq.tryPop(&f)) {
    CHECK(f.device_frame == expected++);
    ++popped;
  }
  CHECK(popped == c.frames);
  AcquisitionEvent e;
  REQUIRE(acq.pollEvent(&e));
  CHECK(e.kind == AcquisitionEvent::Kind::Connected);
  REQUIRE(acq.pollEvent(&e));
  CHECK(e.kind == AcquisitionEvent::Kind::Finished);
  acq.stop();
}

TEST_CASE("a consumer draining at 60 Hz loses nothing from a 400 Hz producer with room to spare") {
  AcquisitionThread acq([] {
    auto s = std::make_unique<TestSource>();
    s->limit = 200;
    return s;
  });
  acq.start();
  std::uint64_t got = 0;
  std::uint32_t last = 0;
  bool ordered = true;
  const auto t0 = std::chrono::steady_clock::now();
  while (got < 200 && std::chrono::steady_clock::now() - t0 < 5s) {
    TrackerFrame f;
    while (acq.tryPop(&f)) {
      ordered = ordered && f.device_frame == last + 1;
      last = f.device_frame;
      ++got;
    }
    std::this_thread::sleep_for(16ms);  // the behaviour under test: a consumer at 60 Hz
  }
  CHECK(got == 200);
  CHECK(ordered);
  CHECK(acq.counters().dropped == 0);
}

TEST_CASE("a lost link reconnects with backoff and goes on") {
  std::atomic<int> opens{0};
  AcquisitionOptions opt;
  opt.reconnect_initial_s = 0.02;
  AcquisitionThread acq(
      [&] {
        auto s = std::make_unique<TestSource>();
        s->rate_hz = 1000;
        s->fail_after = 20;
        s->opens = &opens;
        return s;
      },
      opt);
  acq.start();
  CHECK(test::waitUntil([&] {
    TrackerFrame f;
    while (acq.tryPop(&f)) {
    }
    return acq.counters().reconnects >= 3;
  }));
  acq.stop();
  CHECK(acq.counters().reconnects >= 3);
  CHECK(opens.load() >= 4);
  CHECK(acq.counters().frames >= 60);
  CHECK(acq.counters().crc_errors >= 6);  // counters of earlier links are kept
  CHECK(acq.state() == AcquisitionState::Stopped);
  bool saw_lost = false;
  AcquisitionEvent e;
  while (acq.pollEvent(&e))
    saw_lost = saw_lost || (e.kind == AcquisitionEvent::Kind::Lost && e.text == "cable pulled");
  CHECK(saw_lost);
}

TEST_CASE("a device that cannot be opened is retried until stop, which joins promptly") {
  auto failingOpen = [](std::atomic<int>* opens) {
    return [opens] {
      auto s = std::make_unique<TestSource>();
      s->fail_open = true;
      s->opens = opens;
      return s;
    };
  };
  {  // short backoffs: open after open, each after its wait
    std::atomic<int> opens{0};
    BackoffLog backoffs;
    AcquisitionOptions opt;
    opt.reconnect_initial_s = 0.01;
    opt.reconnect_max_s = 0.05;
    opt.on_backoff = backoffs.recorder();
    AcquisitionThread acq(failingOpen(&opens), opt);
    acq.start();
    CHECK(test::waitUntil([&] { return opens.load() >= 3; }));
    acq.stop();
    CHECK(backoffs.snapshot().size() >= 2);
    AcquisitionEvent e;
    REQUIRE(acq.pollEvent(&e));
    CHECK(e.kind == AcquisitionEvent::Kind::Error);
    CHECK(e.text == "no device");
  }
  // an hour's backoff: stop() cuts it short
  std::atomic<int> opens{0};
  BackoffLog backoffs;
  AcquisitionOptions opt;
  opt.reconnect_initial_s = 3600;
  opt.reconnect_max_s = 3600;
  opt.on_backoff = backoffs.recorder();
  AcquisitionThread acq(failingOpen(&opens), opt);
  acq.start();
  CHECK(test::waitUntil([&] { return !backoffs.snapshot().empty(); }));  // in the wait
  const auto t0 = std::chrono::steady_clock::now();
  acq.stop();
  // not a timing check: a stop() that waited out the backoff would take an hour, not a minute
  CHECK(std::chrono::steady_clock::now() - t0 < 60s);
  CHECK(opens.load() == 1);
}

TEST_CASE("a recording's header names the device as VER did and the rate set on it") {
  const RecordingHeader h = recordingHeaderFor(
      "/dev/ttyUSB0 at 115200 baud",
      {"Polaris Spectra Control Firmware", "P6-01234", "Polaris Spectra Rev 007.000", 20});
  CHECK(h.device == "/dev/ttyUSB0 at 115200 baud (Polaris Spectra Control Firmware, S/N P6-01234)");
  CHECK(h.firmware == "Polaris Spectra Rev 007.000");
  CHECK(h.rate_hz == 20);
  const RecordingHeader unknown = recordingHeaderFor("a test source", {});
  CHECK(unknown.device == "a test source");
  CHECK(unknown.rate_hz == 60);
  CHECK(recordingHeaderFor("x", {"", "S1", "", 0}).device == "x (S/N S1)");
}

TEST_CASE("a link that dies at once backs off further each time") {
  std::atomic<int> opens{0};
  BackoffLog backoffs;
  AcquisitionOptions opt;
  opt.reconnect_initial_s = 0.02;
  opt.reconnect_max_s = 0.16;
  opt.on_backoff = backoffs.recorder();
  AcquisitionThread acq(
      [&] {
        auto s = std::make_unique<TestSource>();
        s->fail_after = 0;  // opens, then fails on its first frame
        s->opens = &opens;
        return s;
      },
      opt);
  acq.start();
  CHECK(test::waitUntil([&] { return backoffs.snapshot().size() >= 6; }));
  acq.stop();
  // each link delivers nothing, so the backoff doubles up to its maximum and stays there
  const std::vector<double> waits = backoffs.snapshot();
  const std::vector<double> expected{0.02, 0.04, 0.08, 0.16, 0.16, 0.16};
  REQUIRE(waits.size() >= expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) CHECK(waits[i] == doctest::Approx(expected[i]));
  CHECK(opens.load() >= 6);
  CHECK(acq.state() == AcquisitionState::Stopped);
}

TEST_CASE("a link lost without reconnecting ends in Finished; the thread runs until stop") {
  AcquisitionOptions opt;
  opt.reconnect = false;
  std::atomic<int> opens{0};
  AcquisitionThread acq(
      [&] {
        auto s = std::make_unique<TestSource>();
        s->fail_after = 5;
        s->opens = &opens;
        return s;
      },
      opt);
  acq.start();
  CHECK(test::waitUntil([&] { return acq.state() == AcquisitionState::Finished; }));
  CHECK(acq.running());  // until stop() joins it: a second start() is not a second thread
  acq.start();
  CHECK(opens.load() == 1);
  acq.stop();
  CHECK_FALSE(acq.running());
  acq.start();  // after stop, a new thread and a new link
  CHECK(test::waitUntil([&] { return opens.load() >= 2; }));
  acq.stop();
  CHECK(opens.load() == 2);
}
