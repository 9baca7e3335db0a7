#include "core/acquisition/recording_writer_thread.h"

#include <chrono>
#include <exception>
#include <readerwriterqueue/readerwriterqueue.h>

namespace romscope {
namespace {

constexpr auto kFlushPeriodNs = static_cast<std::int64_t>(kFlushPeriodS * 1e9);

}  // namespace

RecordingWriterThread::RecordingWriterThread(const std::filesystem::path& path,
                                             const RecordingHeader& header, std::size_t capacity,
                                             WhenQueueFull when_full, bool overwrite)
    : writer_(path, header, overwrite),
      when_full_(when_full),
      queue_(std::make_unique<moodycamel::BlockingReaderWriterQueue<TrackerFrame, 512>>(capacity)) {
  thread_ = std::thread([this] { run(); });
}

RecordingWriterThread::~RecordingWriterThread() {
  stop();
}

bool RecordingWriterThread::push(const TrackerFrame& frame) {
  // after a failure or stop() nothing is taken (stop is called on this thread)
  if (!failed_.load(std::memory_order_acquire) && !stop_.load(std::memory_order_relaxed) &&
      (when_full_ == WhenQueueFull::Grow ? queue_->enqueue(frame) : queue_->try_enqueue(frame)))
    return true;
  lost_.fetch_add(1, std::memory_order_acq_rel);
  return false;
}

void RecordingWriterThread::stop() {
  stop_.store(true, std::memory_order_release);
  if (!thread_.joinable()) return;
  thread_.join();
  // a frame pushed while the writer was failing may have arrived after its last look: count it
  // (the writer thread is gone, so this thread may take the queue's consumer side)
  TrackerFrame frame;
  while (queue_->try_dequeue(frame)) lost_.fetch_add(1, std::memory_order_acq_rel);
  try {
    writer_.close();  // everything is flushed already; a replacement is renamed into place
  } catch (const std::exception& e) {
    if (!failed()) fail(e.what());
  }
}

std::string RecordingWriterThread::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void RecordingWriterThread::fail(const std::string& text) {
  {
    std::lock_guard lock(error_mutex_);
    error_ = text;
  }
  failed_.store(true, std::memory_order_release);
}

bool RecordingWriterThread::append(const TrackerFrame& frame, std::uint64_t* pending) {
  try {
    writer_.append(frame);  // buffered; RecordingWriter also writes out when its buffer fills
  } catch (const std::exception& e) {
    lost_.fetch_add(1 + *pending, std::memory_order_acq_rel);  // this frame and the unflushed
    *pending = 0;
    fail(e.what());
    return false;
  }
  ++*pending;
  return true;
}

bool RecordingWriterThread::flush(std::uint64_t* pending) {
  try {
    writer_.flush();
  } catch (const std::exception& e) {
    lost_.fetch_add(*pending, std::memory_order_acq_rel);
    *pending = 0;
    fail(e.what());
    return false;
  }
  written_.fetch_add(*pending, std::memory_order_acq_rel);
  *pending = 0;
  return true;
}

void RecordingWriterThread::run() {
  std::int64_t last_flush = steadyNowNs();
  std::uint64_t pending = 0;  // appended since the last flush
  bool ok = true;
  TrackerFrame frame;
  while (ok) {
    const bool stopping = stop_.load(std::memory_order_acquire);
    // wake for a frame, or after 0.1 s to look at the flush clock and the stop flag
    if (stopping ? queue_->try_dequeue(frame) : queue_->wait_dequeue_timed(frame, 100'000)) {
      ok = append(frame, &pending);
      while (ok && queue_->try_dequeue(frame)) ok = append(frame, &pending);
    }
    if (!ok) break;
    const std::int64_t now = steadyNowNs();
    if (pending > 0 && (stopping || now - last_flush >= kFlushPeriodNs)) {
      if (!flush(&pending)) break;
      last_flush = now;
    }
    if (stopping) break;
  }
  // after a failure the frames still queued are counted as lost
  while (queue_->try_dequeue(frame)) lost_.fetch_add(1, std::memory_order_acq_rel);
}

}  // namespace romscope
