#pragma once
// The acquisition thread: one producer owns the device and pushes fixed-size TrackerFrame
// records into a single-producer single-consumer lock-free queue (moodycamel ReaderWriterQueue).
// The producer never blocks: a full queue drops the frame and counts it. Start/stop by atomic
// flag and join. Rare events (connected, lost, error text) go through a separate small channel.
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
class ReaderWriterQueue;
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
};

enum class AcquisitionState : int { Stopped, Connecting, Tracking, Lost, Reconnecting, Finished };
const char* stateName(AcquisitionState state);

struct AcquisitionCounters {
  std::uint64_t frames = 0, dropped = 0, reconnects = 0;
  std::uint64_t crc_errors = 0, timeouts = 0, resyncs = 0;
};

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

  SourceFactory factory_;
  AcquisitionOptions options_;
  std::unique_ptr<moodycamel::ReaderWriterQueue<TrackerFrame, 512>> queue_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::atomic<AcquisitionState> state_{AcquisitionState::Stopped};
  // counters written by the producer only, read by anyone
  std::atomic<std::uint64_t> frames_{0}, dropped_{0}, reconnects_{0};
  std::atomic<std::uint64_t> crc_errors_{0}, timeouts_{0}, resyncs_{0};
  std::mutex events_mutex_;
  std::deque<AcquisitionEvent> events_;
};

}  // namespace romscope
