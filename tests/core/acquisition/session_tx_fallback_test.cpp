// The driver's TX fallback (core/ndi/session.cpp) against the in-process emulator with a firmware
// whose BX replies are broken (FaultConfig::broken_bx): after kBxFailuresBeforeTx failed BX
// replies the session polls with TX, says so once, counts it, and delivers the frames the
// emulator reported, pose for pose (TX rounds to 0.01 mm and 1e-4).
#include <chrono>
#include <cmath>
#include <thread>

#include <doctest/doctest.h>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/session_source.h"
#include "core/ndi/session.h"
#include "core/sim/polaris_emulator.h"

using namespace romscope;

namespace {

// A link straight into the emulator, its clock running 10× faster than real time (600 frames/s).
class InProcessLink : public ndi::Transport {
 public:
  explicit InProcessLink(sim::PolarisEmulator* device) : device_(device) {}
  ndi::IoResult write(std::span<const std::uint8_t> bytes, int) override {
    device_->receive(bytes, now(), &pending_);
    return {ndi::IoResult::Status::Ok, bytes.size(), {}};
  }
  ndi::IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      device_->advance(now(), &pending_);
      if (!pending_.empty()) {
        const std::size_t n = std::min(buffer.size(), pending_.size());
        std::copy_n(pending_.begin(), n, buffer.begin());
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
        return {ndi::IoResult::Status::Ok, n, {}};
      }
      if (std::chrono::steady_clock::now() >= until) return {ndi::IoResult::Status::Timeout, 0, {}};
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  void discardInput() override { pending_.clear(); }
  std::string describe() const override { return "in-process emulator"; }

 private:
  double now() const {
    return 10 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  sim::PolarisEmulator* device_;
  std::vector<std::uint8_t> pending_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

sim::EmulatorConfig brokenBx() {
  sim::EmulatorConfig cfg;
  cfg.faults.broken_bx = true;
  return cfg;
}

// frames delivered by poll(), each checked against the frame the emulator reported for it
int pollAndCompare(ndi::Session& session, sim::PolarisEmulator& device, int wanted) {
  int delivered = 0;
  TrackerFrame f;
  // a generous bound (not a timing check): 600 frames/s of emulated time need ~1 s per 600
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (delivered < wanted && std::chrono::steady_clock::now() < give_up) {
    if (!session.poll(&f)) {  // nothing new yet (the same frame again): wait a little
      std::this_thread::sleep_for(std::chrono::microseconds(300));
      continue;
    }
    ++delivered;
    const TrackerFrame& truth = device.lastFrame();
    REQUIRE(f.device_frame == truth.device_frame);
    REQUIRE(f.tool_count == truth.tool_count);
    for (int t = 0; t < f.tool_count; ++t) {
      const auto& a = f.tools[static_cast<std::size_t>(t)];
      const auto& b = truth.tools[static_cast<std::size_t>(t)];
      CHECK(a.handle == b.handle);
      CHECK(a.status == b.status);
      for (int k = 0; a.valid() && k < 3; ++k) CHECK(std::abs(a.t_mm[k] - b.t_mm[k]) <= 0.006);
      for (int k = 0; a.valid() && k < 4; ++k) CHECK(std::abs(a.q[k] - b.q[k]) <= 6e-5);
    }
    REQUIRE(f.stray_count == truth.stray_count);
    for (int s = 0; s < f.stray_count; ++s) {
      const auto& a = f.strays[static_cast<std::size_t>(s)];
      const auto& b = truth.strays[static_cast<std::size_t>(s)];
      CHECK(std::abs(a.x_mm - b.x_mm) <= 0.006f);
      CHECK(std::abs(a.y_mm - b.y_mm) <= 0.006f);
      CHECK(std::abs(a.z_mm - b.z_mm) <= 0.006f);
      CHECK(a.out_of_volume == b.out_of_volume);
    }
  }
  return delivered;
}

}  // namespace

TEST_CASE("a firmware whose BX replies are broken: the session falls back to TX and says so") {
  sim::PolarisEmulator device(brokenBx());
  ndi::SessionConfig sc;
  sc.rate_hz = 600;
  ndi::Session session(sc, [&] { return std::make_unique<InProcessLink>(&device); });
  session.open();
  CHECK_FALSE(session.pollingWithTx());
  CHECK(pollAndCompare(session, device, 200) == 200);
  CHECK(session.pollingWithTx());
  CHECK(session.counters().tx_fallbacks == 1);
  CHECK(session.counters().crc_errors >= static_cast<std::uint64_t>(ndi::kBxFailuresBeforeTx));
  std::string notice;
  REQUIRE(session.takeNotice(&notice));
  CHECK(notice.find("polling with TX") != std::string::npos);
  CHECK_FALSE(session.takeNotice(&notice));  // said once
  CHECK(session.log().back() == notice);
}

TEST_CASE("a sound BX firmware with 2 % corrupted replies stays on BX") {
  sim::EmulatorConfig cfg;
  cfg.faults.corrupt_reply_probability = 0.02;
  sim::PolarisEmulator device(cfg);
  ndi::SessionConfig sc;
  sc.rate_hz = 600;
  ndi::Session session(sc, [&] { return std::make_unique<InProcessLink>(&device); });
  session.open();
  CHECK(pollAndCompare(session, device, 600) == 600);
  CHECK(session.counters().crc_errors > 0);
  CHECK_FALSE(session.pollingWithTx());
  CHECK(session.counters().tx_fallbacks == 0);
}

TEST_CASE("the acquisition thread reports the fallback as an event and a counter, frames go on") {
  sim::PolarisEmulator device(brokenBx());  // used on the acquisition thread only
  ndi::SessionConfig sc;
  sc.rate_hz = 600;
  AcquisitionThread acq([&] {
    return std::make_unique<SessionSource>(
        sc, [&] { return std::make_unique<InProcessLink>(&device); });
  });
  acq.start();
  int frames = 0;
  bool told = false;
  TrackerFrame f;
  for (int i = 0; i < 2000 && (frames < 100 || !told); ++i) {
    if (acq.waitPop(&f, 5'000)) ++frames;
    AcquisitionEvent e;
    while (acq.pollEvent(&e))
      if (e.kind == AcquisitionEvent::Kind::Connected &&
          e.text.find("polling with TX") != std::string::npos)
        told = true;
  }
  acq.stop();
  CHECK(told);
  CHECK(frames >= 100);
  CHECK(acq.counters().tx_fallbacks == 1);
  CHECK(acq.counters().reconnects == 0);
}
