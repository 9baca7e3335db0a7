// The soak (issue 12): one hour of tracking at 60 Hz with 2 % corrupted replies and a pulled cable
// every 5 minutes (3 s of silence each), through the real driver (ndi::Session) and the real
// acquisition thread (its reconnects included), against the in-process emulator on a virtual
// clock: each BX the host sends moves the clock one frame on (the host asks for every frame once),
// any other command 2 ms, a read that times out by its timeout. So the hour passes as fast as the
// code runs, and the accounting is exact: every frame the tracker made (its 60 Hz counter's span)
// is received by the consumer, dropped by the queue, or counted as missed (within a link by the
// driver, across a reconnect by the acquisition thread). No crash, memory flat.
// (The same over a real pty, accelerated, is `romscope_acquisition_bench soak`.)
#include <cstdio>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/acquisition/acquisition.h"
#include "core/ndi/session.h"
#include "core/sim/polaris_emulator.h"
#include "tools/rss_kb.h"

using namespace romscope;

namespace {

struct VirtualTracker {
  explicit VirtualTracker(const sim::EmulatorConfig& cfg) : device(cfg) {}
  sim::PolarisEmulator device;
  double now = 0;    // emulated seconds
  double up_at = 0;  // the cable is back at this time
  int links = 0;     // transports opened
};

constexpr double kDownS = 3.0;

// One plugged-in cable to the virtual tracker; it reads Closed once the tracker drops it.
class VirtualLink : public ndi::Transport {
 public:
  explicit VirtualLink(VirtualTracker* t) : t_(t) { ++t_->links; }
  ndi::IoResult write(std::span<const std::uint8_t> bytes, int) override {
    if (closed_) return {ndi::IoResult::Status::Closed, 0, "cable pulled"};
    const bool poll = bytes.size() >= 2 && (bytes[0] == 'B' || bytes[0] == 'T') && bytes[1] == 'X';
    t_->now += poll ? 1.0 / 60 : 0.002;
    if (t_->device.wantsDisconnect(t_->now)) {
      t_->device.linkDropped(t_->now, kDownS);
      t_->up_at = t_->now + kDownS;
      closed_ = true;
      return {ndi::IoResult::Status::Closed, 0, "cable pulled"};
    }
    if (t_->now >= t_->up_at) t_->device.receive(bytes, t_->now, &pending_);  // else: silence
    return {ndi::IoResult::Status::Ok, bytes.size(), {}};
  }
  ndi::IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    if (closed_) return {ndi::IoResult::Status::Closed, 0, "cable pulled"};
    t_->device.advance(t_->now, &pending_);
    if (pending_.empty()) {
      t_->now += timeout_ms / 1000.0;
      return {ndi::IoResult::Status::Timeout, 0, {}};
    }
    const std::size_t n = std::min(buffer.size(), pending_.size() - at_);
    std::copy_n(pending_.begin() + static_cast<std::ptrdiff_t>(at_), n, buffer.begin());
    at_ += n;
    if (at_ == pending_.size()) {
      pending_.clear();
      at_ = 0;
    }
    return {ndi::IoResult::Status::Ok, n, {}};
  }
  void discardInput() override {
    pending_.clear();
    at_ = 0;
  }
  std::string describe() const override { return "virtual tracker"; }

 private:
  VirtualTracker* t_;
  std::vector<std::uint8_t> pending_;
  std::size_t at_ = 0;
  bool closed_ = false;
};

// The session as a frame source without real-time pacing (the virtual clock paces it).
class VirtualSource : public FrameSource {
 public:
  explicit VirtualSource(VirtualTracker* t)
      : session_(ndi::SessionConfig{}, [t] { return std::make_unique<VirtualLink>(t); }) {}
  void open() override { session_.open(); }
  bool poll(TrackerFrame* f) override { return session_.poll(f); }
  void close() override { session_.close(); }
  std::string describe() const override { return "virtual tracker"; }
  void sourceCounters(std::uint64_t* c, std::uint64_t* t, std::uint64_t* r) const override {
    *c = session_.counters().crc_errors;
    *t = session_.counters().timeouts;
    *r = session_.counters().resyncs;
  }
  std::uint64_t missedFrames() const override { return session_.counters().missed_frames; }
  std::uint32_t frameStep() const override { return session_.frameStep(); }

 private:
  ndi::Session session_;
};

// The sanitizers keep freed memory in quarantine and shadow maps, so RSS grows without a leak
// there (LeakSanitizer's check at exit covers the ASan build); the release build checks RSS.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kRssIsFlatWhenNoLeak = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kRssIsFlatWhenNoLeak = false;
#else
constexpr bool kRssIsFlatWhenNoLeak = true;
#endif
#else
constexpr bool kRssIsFlatWhenNoLeak = true;
#endif

}  // namespace

TEST_CASE("soak: 1 h at 60 Hz, 2 % corrupted replies, a disconnect every 5 min: all accounted") {
  sim::EmulatorConfig cfg;
  cfg.faults.corrupt_reply_probability = 0.02;
  cfg.faults.disconnect_after_s = 300;
  VirtualTracker tracker(cfg);  // used on the acquisition thread only, until it is stopped
  AcquisitionOptions options;
  // the default queue (1024 frames): its pages are all touched within the first 10 minutes, so
  // RSS from then on shows what the code keeps, not a queue filling up for the first time
  options.reconnect_initial_s = 0.01;  // real seconds: the virtual clock does not wait for it
  AcquisitionThread acq([&tracker] { return std::make_unique<VirtualSource>(&tracker); }, options);
  acq.start();

  constexpr std::uint32_t kHour = 60 * 3600;  // frame-counter ticks
  std::uint64_t received = 0, gaps = 0, went_back = 0;
  std::uint32_t first = 0, last = 0;
  long rss_start = 0;
  TrackerFrame f;
  while (last < kHour) {
    if (!acq.waitPop(&f, 5'000'000)) break;  // the producer stopped delivering: fails below
    if (received++ == 0) first = f.device_frame;
    if (received > 1 && f.device_frame <= last) ++went_back;
    if (received > 1 && f.device_frame > last + 1) gaps += f.device_frame - last - 1;
    last = f.device_frame;
    if (rss_start == 0 && last >= 60 * 600) rss_start = rssKb();  // after 10 min: warm
  }
  const long rss_end = rssKb();  // at the hour, before the teardown
  acq.stop();
  while (acq.tryPop(&f)) {  // queued when it stopped: received too
    ++received;
    if (f.device_frame > last + 1) gaps += f.device_frame - last - 1;
    last = f.device_frame;
  }
  const AcquisitionCounters c = acq.counters();
  const sim::EmulatorCounters e = tracker.device.counters();
  const std::uint64_t expected = last - first + 1;
  MESSAGE("expected " << expected << ", received " << received << ", dropped " << c.dropped
                      << ", missed " << c.missed_frames << ", CRC errors " << c.crc_errors
                      << ", corrupted " << e.corrupted << ", reconnects " << c.reconnects
                      << ", disconnects " << e.disconnects << ", RSS " << rss_start << " → "
                      << rss_end << " kB");
  REQUIRE(last >= kHour);
  CHECK(went_back == 0);
  CHECK(expected == received + c.dropped + c.missed_frames);  // every frame accounted for
  CHECK(gaps == c.dropped + c.missed_frames);                 // and counted where it was lost
  CHECK(c.reconnects == e.disconnects);                       // each pulled cable: one reconnect
  CHECK(e.disconnects >= 11);                                 // every ~5 min of the hour
  CHECK(c.crc_errors >= e.corrupted / 2);  // the corrupted replies were seen (some hit commands)
  if (kRssIsFlatWhenNoLeak)
    CHECK(rss_end - rss_start < 4096);  // flat: < 20 bytes a frame over 216,000 frames
}
