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

// A link straight into the emulator on an emulated clock of its own: every read moves it on by
// kReadStep_s, and a read that finds nothing steps it on until a reply is due or its timeout (in
// emulated time) is spent. Nothing waits for real time, so the test runs alike on any load.
class InProcessLink : public ndi::Transport {
 public:
  static constexpr double kReadStep_s = 0.001;
  explicit InProcessLink(sim::PolarisEmulator* device) : device_(device) {}
  ndi::IoResult write(std::span<const std::uint8_t> bytes, int) override {
    device_->receive(bytes, now_, &pending_);
    return {ndi::IoResult::Status::Ok, bytes.size(), {}};
  }
  ndi::IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    const double until = now_ + timeout_ms / 1000.0;
    for (;;) {
      now_ += kReadStep_s;
      device_->advance(now_, &pending_);
      if (!pending_.empty()) {
        const std::size_t n = std::min(buffer.size(), pending_.size());
        std::copy_n(pending_.begin(), n, buffer.begin());
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
        return {ndi::IoResult::Status::Ok, n, {}};
      }
      if (now_ >= until) return {ndi::IoResult::Status::Timeout, 0, {}};
    }
  }
  void discardInput() override { pending_.clear(); }
  std::string describe() const override { return "in-process emulator"; }

 private:
  sim::PolarisEmulator* device_;
  std::vector<std::uint8_t> pending_;
  double now_ = 0;  // emulated seconds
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
  // each poll moves the link's clock on (InProcessLink), so a new frame comes within a few
  // polls; the bound only stops a broken session from looping for ever
  for (int polls = 0; delivered < wanted && polls < 100 * wanted; ++polls) {
    if (!session.poll(&f)) continue;  // nothing new yet (the same frame again)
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
