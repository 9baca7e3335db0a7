#pragma once
// The acquisition thread: one producer owns the device and pushes fixed-size TrackerFrame
// records into a single-producer single-consumer lock-free queue (moodycamel ReaderWriterQueue).
// The producer never blocks: a full queue drops the frame and counts it. Start/stop by atomic
// flag and join. Rare events (connected, lost, error text) go through a separate small channel.
// Steady-state tracking allocates nothing on this thread (TrackerFrame is fixed-size, the queue
// is preallocated, the source reuses its buffers): tests/core/acquisition/alloc counts it.
//
// Latency: a frame's host_time_ns is taken right after the read() that returned the reply's last
// byte; queued_ns just before the enqueue. A consumer that wants the frame as soon as it is there
// waits in waitPop() (a semaphore: no spinning) and reads the clock once it holds the frame.
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/tracking/tracker_frame.h"

namespace moodycamel {
template <typename T, std::size_t MAX_BLOCK_SIZE>
class BlockingReaderWriterQueue;
}

namespace romscope {

// Which device a source is (kept with every exam): the VER reply's first line, serial number and
// freeze tag for a tracker; "recording" and its header for a replay.
struct SourceIdentity {
  std::string model;
  std::string serial;
  std::string firmware;
  double rate_hz =
      0;  // the frame rate the source runs at (the rate set on the tracker); 0: unknown
};

// What the producer reads frames from: a tracker session, a replayed recording, a test source.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual void open() = 0;  // throws std::exception on failure
  // true with a new frame; false when none is ready yet (the loop calls again). Throws when the
  // link is lost.
  virtual bool poll(TrackerFrame* frame) = 0;
  virtual void close() = 0;
  virtual std::string describe() const = 0;
  virtual SourceIdentity identity() const { return {}; }  // valid after open()
  // Counters the source keeps (CRC errors …), copied into AcquisitionCounters on each frame.
  virtual void sourceCounters(std::uint64_t* crc_errors, std::uint64_t* timeouts,
                              std::uint64_t* resyncs) const = 0;
  // true when the source has no more frames (a replay at its end); the thread then finishes.
  virtual bool finished() const { return false; }
  // Tracker frames the link skipped (frame-counter gaps) and TX fallbacks (0 where not known).
  virtual std::uint64_t missedFrames() const { return 0; }
  // Frame-counter steps per frame (a 60 Hz counter at 20 Hz: 3); 0 when frame numbers do not
  // count tracker frames. With it the thread counts frames missed across a reconnect too.
  virtual std::uint32_t frameStep() const { return 0; }
  virtual std::uint64_t txFallbacks() const { return 0; }
  // A change in how the source reads (the TX fallback): true once with its text. Published as a
  // Connected event with the same identity.
  virtual bool takeNotice(std::string* /*text*/) { return false; }
};

enum class AcquisitionState : int { Stopped, Connecting, Tracking, Lost, Reconnecting, Finished };
const char* stateName(AcquisitionState state);

struct AcquisitionCounters {
  std::uint64_t frames = 0, dropped = 0, reconnects = 0;
  std::uint64_t crc_errors = 0, timeouts = 0, resyncs = 0;
  // tracker frames never delivered: skipped within a link (the source's count) and missed while
  // the link was down (frame-counter gap across a reconnect); dropped ones are in dropped
  std::uint64_t missed_frames = 0;
  std::uint64_t tx_fallbacks = 0;  // links that fell back from BX to TX polling
};

// Connected also comes again, with the same identity, when the source changes how it reads (the
// TX fallback); its text then says so.
struct AcquisitionEvent {
  enum class Kind { Connected, Lost, Error, Finished } kind = Kind::Connected;
  std::string text;
  SourceIdentity identity;  // Connected: the device connected to
};

struct AcquisitionOptions {
  std::size_t queue_capacity = 1024;  // frames at least (~17 s at 60 Hz); rounded up to a block
  double reconnect_initial_s = 0.25;  // backoff doubles up to the maximum
  double reconnect_max_s = 4.0;
  bool reconnect = true;  // false: a lost link ends the thread (Finished)
  // Called on the acquisition thread with each backoff's length (s) before it waits: tests
  // check the sequence of backoffs instead of counting opens in a timed window.
  std::function<void(double seconds)> on_backoff;
};

class AcquisitionThread {
 public:
  using SourceFactory = std::function<std::unique_ptr<FrameSource>()>;
  AcquisitionThread(SourceFactory factory, AcquisitionOptions options = {});
  ~AcquisitionThread();  // stops and joins
  AcquisitionThread(const AcquisitionThread&) = delete;
  AcquisitionThread& operator=(const AcquisitionThread&) = delete;

  void start();
  void stop();  // sets the flag, joins
  bool running() const { return running_.load(std::memory_order_acquire); }

  // Consumer side (one thread): never blocks.
  bool tryPop(TrackerFrame* frame);
  // Waits up to timeout_us for a frame (a semaphore the producer signals; no spinning).
  bool waitPop(TrackerFrame* frame, std::int64_t timeout_us);
  std::size_t queued() const;
  bool pollEvent(AcquisitionEvent* event);

  AcquisitionState state() const { return state_.load(std::memory_order_acquire); }
  // CPU time the producer thread has used so far (seconds); 0 when not running.
  double cpuSeconds() const;
  AcquisitionCounters counters() const;

 private:
  void run();
  void publish(AcquisitionEvent::Kind kind, std::string text, SourceIdentity identity = {});
  bool waitFor(double seconds);  // false when stopping
  // streams frames from an open source until stop, its end, or a throw (link lost)
  // last_frame: the device frame number last delivered, kept across links (0: none yet)
  // base: counters of earlier links (frames missed across this reconnect are added to it)
  void track(FrameSource& source, AcquisitionCounters& base, std::uint32_t* last_frame);
  void storeSourceCounters(const FrameSource& source, const AcquisitionCounters& base);

  SourceFactory factory_;
  AcquisitionOptions options_;
  std::unique_ptr<moodycamel::BlockingReaderWriterQueue<TrackerFrame, 512>> queue_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::atomic<AcquisitionState> state_{AcquisitionState::Stopped};
  // counters written by the producer only, read by anyone
  std::atomic<std::uint64_t> frames_{0}, dropped_{0}, reconnects_{0};
  std::atomic<std::uint64_t> crc_errors_{0}, timeouts_{0}, resyncs_{0};
  std::atomic<std::uint64_t> missed_{0}, tx_fallbacks_{0};
  std::mutex events_mutex_;
  std::deque<AcquisitionEvent> events_;
};

}  // namespace romscope
