#pragma once
// A recording written off the caller's thread (the visualiser's UI thread): push() hands a
// fixed-size TrackerFrame to a bounded single-producer single-consumer queue and returns at once;
// a background thread appends the frames to a RecordingWriter (core/io/recording.h).
//
// Flush policy: the writer thread flushes (fwrite + fflush) at least every kFlushPeriodS = 0.5 s
// while frames come (it wakes at least every 0.1 s to look), and at stop(). A crash of the program
// therefore loses at most the last 0.5 s of frames plus what was still queued (the queue drains in
// well under a millisecond per frame): ≤ 1 s in all. The file itself still opens (the format
// keeps every complete record).
//
// Nothing is lost silently: a frame that finds the queue full, or arrives after a write error, is
// counted (lost()). A write error stops the writing; error() then holds its text (the file keeps
// what was flushed before it). Start/stop by an atomic flag and join; one producer thread only.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/io/recording.h"
#include "core/tracking/tracker_frame.h"

namespace moodycamel {
template <typename T, std::size_t MAX_BLOCK_SIZE>
class BlockingReaderWriterQueue;
}

namespace romscope {

inline constexpr double kFlushPeriodS = 0.5;

// What push() does when the queue is full: the visualiser's UI thread must never wait or
// allocate, so it counts the frame as lost; a command line (record, measure --record) must lose
// nothing, so the queue grows (it allocates a block and keeps the frame).
enum class WhenQueueFull { CountLost, Grow };

class RecordingWriterThread {
 public:
  // Creates the file (throws InputError naming it; an existing recording is refused unless
  // overwrite, and then replaced only by stop(), as RecordingWriter does) and starts the writer
  // thread. capacity: frames the queue holds before when_full applies (4096 ≈ 68 s at 60 Hz).
  RecordingWriterThread(const std::filesystem::path& path, const RecordingHeader& header,
                        std::size_t capacity = 4096,
                        WhenQueueFull when_full = WhenQueueFull::CountLost, bool overwrite = false);
  ~RecordingWriterThread();  // stop()
  RecordingWriterThread(const RecordingWriterThread&) = delete;
  RecordingWriterThread& operator=(const RecordingWriterThread&) = delete;

  // Producer side (one thread): never blocks; allocates only with WhenQueueFull::Grow. false
  // when the frame was not taken (queue full, writing failed, or stopped); it is then counted
  // in lost().
  bool push(const TrackerFrame& frame);
  // Writes everything queued, flushes, joins, closes the file (a replacement is renamed into
  // place now; a failure there shows in failed()); call it on the producer's thread. Idempotent.
  void stop();

  // frames flushed to the file (so far: it grows at each flush); after stop() every frame pushed
  // is in written() or lost()
  std::uint64_t written() const { return written_.load(std::memory_order_acquire); }
  std::uint64_t lost() const { return lost_.load(std::memory_order_acquire); }
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  std::string error() const;  // empty unless failed()

 private:
  void run();
  // false after a write error; *pending counts frames appended since the last flush
  bool append(const TrackerFrame& frame, std::uint64_t* pending);
  bool flush(std::uint64_t* pending);
  void fail(const std::string& text);

  RecordingWriter writer_;
  WhenQueueFull when_full_;
  std::unique_ptr<moodycamel::BlockingReaderWriterQueue<TrackerFrame, 512>> queue_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> written_{0}, lost_{0};
  mutable std::mutex error_mutex_;
  std::string error_;
};

}  // namespace romscope
