#include "app/session/live_session.h"

#include <utility>

#include "core/acquisition/recording_source.h"

namespace romscope::app {

const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::Requested:
      return "stop requested";
    case StopReason::Signal:
      return "signal";
    case StopReason::EndOfSource:
      return "end of source";
    case StopReason::Seconds:
      return "--seconds reached";
    case StopReason::NoDevice:
      return "no device";
  }
  return "?";
}

LiveSession::LiveSession(DeviceSource device, LiveSessionOptions options)
    : device_(std::move(device)), options_(std::move(options)), acquisition_(device_.factory) {
  if (!options_.observed.empty()) observer_.emplace(options_.observed, options_.tool_of);
  if (options_.exam) exam_.emplace(*options_.exam, options_.stillness);
}

LiveSession::~LiveSession() {
  acquisition_.stop();
}

double LiveSession::timeOf(const TrackerFrame& frame) const {
  return static_cast<double>(frame.host_time_ns - first_ns_.value_or(frame.host_time_ns)) * 1e-9;
}

void LiveSession::takeEvents(const LiveSessionHooks& hooks, std::optional<StopReason>* reason) {
  AcquisitionEvent event;
  while (acquisition_.pollEvent(&event)) {
    if (event.kind == AcquisitionEvent::Kind::Connected) identity_ = event.identity;
    if (hooks.event) hooks.event(event);
    // never connected: a wrong path or a device that is not there (once tracking, the thread
    // reconnects by itself and the session goes on)
    if (event.kind == AcquisitionEvent::Kind::Error && !tracked() && !*reason)
      *reason = StopReason::NoDevice;
  }
}

bool LiveSession::deliver(const TrackerFrame& frame, const LiveSessionHooks& hooks) {
  if (!first_ns_) {
    first_ns_ = frame.host_time_ns;
    // created with the first frame: its header names the device as the Connected event did
    if (!options_.record_path.empty())
      recorder_ = std::make_unique<RecordingWriter>(
          options_.record_path, recordingHeaderFor(device_.description, identity_),
          options_.overwrite);
    if (hooks.first_frame) hooks.first_frame(frame);
  }
  if (options_.seconds > 0 && timeOf(frame) > options_.seconds) return false;
  if (recorder_) {
    recorder_->append(frame);
    ++recorded_;
  }
  ++delivered_;
  if (hooks.frame) hooks.frame(frame);
  return true;
}

std::optional<StopReason> LiveSession::stopAsked(const std::optional<SignalGuard>& signals) const {
  if (stop_requested_.load(std::memory_order_acquire)) return StopReason::Requested;
  if (signals && signals->stopRequested()) return StopReason::Signal;
  if (acquisition_.state() == AcquisitionState::Finished && acquisition_.queued() == 0)
    return StopReason::EndOfSource;
  return std::nullopt;
}

StopReason LiveSession::run(const LiveSessionHooks& hooks) {
  std::optional<SignalGuard> signals;
  if (options_.handle_signals) signals.emplace();
  stop_requested_.store(false, std::memory_order_release);
  acquisition_.start();
  std::optional<StopReason> reason;
  auto next_tick = std::chrono::steady_clock::now() + options_.tick_period;
  const auto wait_us =
      std::chrono::duration_cast<std::chrono::microseconds>(options_.wait_deadline).count();
  while (!reason) {
    // woken by a frame or the deadline; the events before it (Connected: the identity the
    // recording's header takes) are read first
    TrackerFrame frame;
    bool have = acquisition_.waitPop(&frame, wait_us);
    takeEvents(hooks, &reason);
    for (; have && !reason; have = acquisition_.tryPop(&frame))
      if (!deliver(frame, hooks)) reason = StopReason::Seconds;
    if (!reason) reason = stopAsked(signals);
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_tick) {
      next_tick = now + options_.tick_period;
      if (hooks.tick) hooks.tick();
    }
  }
  finish(hooks, *reason != StopReason::Seconds);
  return *reason;
}

// The thread stops; what it had queued is delivered like any frame (up to --seconds), then the
// recording is flushed and closed (replacing one: renamed into place).
void LiveSession::finish(const LiveSessionHooks& hooks, bool within_seconds) {
  acquisition_.stop();
  TrackerFrame frame;
  while (within_seconds && tracked() && acquisition_.tryPop(&frame))
    if (!deliver(frame, hooks)) break;
  AcquisitionEvent event;
  while (acquisition_.pollEvent(&event))
    if (hooks.event) hooks.event(event);
  if (recorder_) recorder_->close();
}

}  // namespace romscope::app
