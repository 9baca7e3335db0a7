#include "core/acquisition/acquisition.h"

#include <chrono>
#include <ctime>
#include <exception>
#include <pthread.h>
#include <readerwriterqueue/readerwriterqueue.h>

namespace romscope {

const char* stateName(AcquisitionState s) {
  switch (s) {
    case AcquisitionState::Stopped:
      return "stopped";
    case AcquisitionState::Connecting:
      return "connecting";
    case AcquisitionState::Tracking:
      return "tracking";
    case AcquisitionState::Lost:
      return "lost";
    case AcquisitionState::Reconnecting:
      return "reconnecting";
    case AcquisitionState::Finished:
      return "finished";
  }
  return "?";
}

AcquisitionThread::AcquisitionThread(SourceFactory factory, AcquisitionOptions options)
    : factory_(std::move(factory)),
      options_(options),
      queue_(std::make_unique<moodycamel::BlockingReaderWriterQueue<TrackerFrame, 512>>(
          options.queue_capacity)) {}

AcquisitionThread::~AcquisitionThread() {
  stop();
}

void AcquisitionThread::start() {
  if (running_.exchange(true)) return;
  stop_.store(false, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

void AcquisitionThread::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
}

bool AcquisitionThread::tryPop(TrackerFrame* frame) {
  return queue_->try_dequeue(*frame);
}

bool AcquisitionThread::waitPop(TrackerFrame* frame, std::int64_t timeout_us) {
  return queue_->wait_dequeue_timed(*frame, timeout_us);
}

std::size_t AcquisitionThread::queued() const {
  return queue_->size_approx();
}

bool AcquisitionThread::pollEvent(AcquisitionEvent* event) {
  std::lock_guard lock(events_mutex_);
  if (events_.empty()) return false;
  *event = std::move(events_.front());
  events_.pop_front();
  return true;
}

AcquisitionCounters AcquisitionThread::counters() const {
  AcquisitionCounters c;
  c.frames = frames_.load(std::memory_order_relaxed);
  c.dropped = dropped_.load(std::memory_order_relaxed);
  c.reconnects = reconnects_.load(std::memory_order_relaxed);
  c.crc_errors = crc_errors_.load(std::memory_order_relaxed);
  c.timeouts = timeouts_.load(std::memory_order_relaxed);
  c.resyncs = resyncs_.load(std::memory_order_relaxed);
  c.missed_frames = missed_.load(std::memory_order_relaxed);
  c.tx_fallbacks = tx_fallbacks_.load(std::memory_order_relaxed);
  return c;
}

double AcquisitionThread::cpuSeconds() const {
  if (!running_.load(std::memory_order_acquire)) return 0;
  clockid_t clock;
  // const_cast: native_handle() is not const, reading the clock id changes nothing
  auto& thread = const_cast<std::thread&>(thread_);
  if (!thread.joinable() || pthread_getcpuclockid(thread.native_handle(), &clock) != 0) return 0;
  timespec ts{};
  if (clock_gettime(clock, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void AcquisitionThread::publish(AcquisitionEvent::Kind kind, std::string text,
                                SourceIdentity identity) {
  std::lock_guard lock(events_mutex_);
  if (events_.size() >= 256) events_.pop_front();  // a small channel: keep the newest
  events_.push_back({kind, std::move(text), std::move(identity)});
}

bool AcquisitionThread::waitFor(double seconds) {
  if (options_.on_backoff) options_.on_backoff(seconds);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (stop_.load(std::memory_order_acquire)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return !stop_.load(std::memory_order_acquire);
}

// frames a link must deliver (a second at 60 Hz) before a loss restarts the backoff
constexpr std::uint64_t kHealthyLinkFrames = 60;

// The source's counters on top of those of earlier links (base).
void AcquisitionThread::storeSourceCounters(const FrameSource& source,
                                            const AcquisitionCounters& base) {
  std::uint64_t crc = 0, to = 0, rs = 0;
  source.sourceCounters(&crc, &to, &rs);
  crc_errors_.store(base.crc_errors + crc, std::memory_order_relaxed);
  timeouts_.store(base.timeouts + to, std::memory_order_relaxed);
  resyncs_.store(base.resyncs + rs, std::memory_order_relaxed);
  missed_.store(base.missed_frames + source.missedFrames(), std::memory_order_relaxed);
  tx_fallbacks_.store(base.tx_fallbacks + source.txFallbacks(), std::memory_order_relaxed);
}

// The hot loop: nothing here allocates per frame (the notice text only when there is one).
void AcquisitionThread::track(FrameSource& source, AcquisitionCounters& base,
                              std::uint32_t* last_frame) {
  TrackerFrame frame;
  std::string notice;
  bool first = true;
  const std::uint32_t step = source.frameStep();
  while (!stop_.load(std::memory_order_acquire)) {
    if (!source.poll(&frame)) {
      if (source.finished()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    // the first frame of a new link: the frames the tracker made while the link was down
    if (first && step > 0 && *last_frame != 0 && frame.device_frame > *last_frame + step)
      base.missed_frames += (frame.device_frame - *last_frame) / step - 1;
    first = false;
    *last_frame = frame.device_frame;
    // never blocks: try_enqueue fails instead of allocating when the queue is full
    frame.queued_ns = steadyNowNs();
    if (queue_->try_enqueue(frame))
      frames_.fetch_add(1, std::memory_order_relaxed);
    else
      dropped_.fetch_add(1, std::memory_order_relaxed);
    storeSourceCounters(source, base);
    if (source.takeNotice(&notice))
      publish(AcquisitionEvent::Kind::Connected, notice, source.identity());
  }
}

void AcquisitionThread::run() {
  double backoff = options_.reconnect_initial_s;
  AcquisitionCounters base;  // counters of earlier links
  std::uint32_t last_frame = 0;
  bool first = true;
  while (!stop_.load(std::memory_order_acquire)) {
    state_.store(first ? AcquisitionState::Connecting : AcquisitionState::Reconnecting);
    std::unique_ptr<FrameSource> source;
    try {
      source = factory_();
      source->open();
    } catch (const std::exception& e) {
      publish(AcquisitionEvent::Kind::Error, e.what());
      if (!options_.reconnect) break;
      state_.store(AcquisitionState::Lost);
      if (!waitFor(backoff)) break;
      backoff = std::min(backoff * 2, options_.reconnect_max_s);
      continue;
    }
    if (!first) reconnects_.fetch_add(1, std::memory_order_relaxed);
    first = false;
    const std::uint64_t frames_at_connect = frames_.load(std::memory_order_relaxed);
    state_.store(AcquisitionState::Tracking);
    publish(AcquisitionEvent::Kind::Connected, source->describe(), source->identity());
    try {
      track(*source, base, &last_frame);
      const bool ended = source->finished();
      source->close();
      if (ended) publish(AcquisitionEvent::Kind::Finished, source->describe() + ": end of data");
      break;
    } catch (const std::exception& e) {
      storeSourceCounters(*source, base);
      base = counters();
      try {
        source->close();
      } catch (...) {
      }
      publish(AcquisitionEvent::Kind::Lost, e.what());
      state_.store(AcquisitionState::Lost);
      if (!options_.reconnect) {
        publish(AcquisitionEvent::Kind::Finished, "link lost");
        break;
      }
      // a link that delivered a second of frames starts the backoff over; one that dies at once
      // (a device that answers the setup and then fails) backs off further each time
      const std::uint64_t delivered = frames_.load(std::memory_order_relaxed) - frames_at_connect;
      if (delivered >= kHealthyLinkFrames) backoff = options_.reconnect_initial_s;
      if (!waitFor(backoff)) break;
      backoff = std::min(backoff * 2, options_.reconnect_max_s);
    }
  }
  // the one exit: running_ stays set until stop() has joined the thread
  state_.store(stop_.load() ? AcquisitionState::Stopped : AcquisitionState::Finished);
}

}  // namespace romscope
