#include "app/session/live_session.h"

#include <utility>

#include "core/acquisition/recording_source.h"
#include "core/error/error.h"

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

LiveSession::LiveSession(Recording replayed, std::string replay_description,
                         LiveSessionOptions options)
    : LiveSession(DeviceSource{}, std::move(options)) {
  device_.description = std::move(replay_description);
  device_.replay = true;
  identity_ = recordingIdentity(replayed.header);
  player_.emplace(std::move(replayed));
}

LiveSession::~LiveSession() {
  acquisition_.stop();
  if (recorder_) recorder_->stop();  // flushed and closed; errors were reported while running
}

double LiveSession::timeOf(const TrackerFrame& frame) const {
  return static_cast<double>(frame.host_time_ns - first_ns_.value_or(frame.host_time_ns)) * 1e-9;
}

std::uint64_t LiveSession::recordedFrames() const {
  return recorder_ ? recorder_->written() : last_recording_.written;
}

std::uint64_t LiveSession::recordingLost() const {
  return recorder_ ? recorder_->lost() : last_recording_.lost;
}

void LiveSession::startRecording(const std::string& path, bool overwrite) {
  stopRecording();
  recorder_ = std::make_unique<RecordingWriterThread>(
      path, recordingHeaderFor(device_.description, identity_), 4096, options_.recording_when_full,
      overwrite);
  recording_path_ = path;
}

RecordingSummary LiveSession::stopRecording() {
  if (!recorder_) return {};
  recorder_->stop();  // writes what is queued, flushes, joins, closes
  last_recording_ = {recording_path_, recorder_->written(), recorder_->lost(), recorder_->error()};
  recorder_.reset();
  return last_recording_;
}

// A failed recording is stopped (what was flushed stays on disk) and reported: to the hook, or
// thrown when the caller has none.
void LiveSession::checkRecorder(const LiveSessionHooks& hooks) {
  if (!recorder_ || !recorder_->failed()) return;
  const RecordingSummary s = stopRecording();
  const std::string text = s.error + " (" + std::to_string(s.written) + " frames written, " +
                           std::to_string(s.lost) + " lost; recording stopped)";
  if (!hooks.recording_failed) throw Error(ErrorKind::Input, text);
  hooks.recording_failed(text);
}

void LiveSession::takeEvents(const LiveSessionHooks& hooks, std::optional<StopReason>* reason) {
  AcquisitionEvent event;
  while (acquisition_.pollEvent(&event)) {
    if (event.kind == AcquisitionEvent::Kind::Connected) identity_ = event.identity;
    if (hooks.event) hooks.event(event);
    // never connected: a wrong path or a device that is not there (once tracking, the thread
    // reconnects by itself and the session goes on)
    if (event.kind == AcquisitionEvent::Kind::Error && !tracked() && !*reason &&
        options_.end_without_device)
      *reason = StopReason::NoDevice;
  }
}

bool LiveSession::deliver(const TrackerFrame& frame, const LiveSessionHooks& hooks) {
  if (!first_ns_) {
    first_ns_ = frame.host_time_ns;
    // created with the first frame: its header names the device as the Connected event did
    if (!options_.record_path.empty()) startRecording(options_.record_path, options_.overwrite);
    if (hooks.first_frame) hooks.first_frame(frame);
  }
  if (options_.seconds > 0 && timeOf(frame) > options_.seconds) return false;
  if (recorder_) recorder_->push(frame);  // never waits; the writer thread writes and flushes
  ++delivered_;
  if (hooks.frame) hooks.frame(frame);
  return true;
}

void LiveSession::deliverQueued(const LiveSessionHooks& hooks, PollResult* result,
                                std::optional<StopReason>* reason) {
  TrackerFrame frame;
  while (!*reason && acquisition_.tryPop(&frame)) {
    if (result->frames == 0) result->oldest_queued_ns = frame.queued_ns;
    if (!deliver(frame, hooks)) {
      *reason = StopReason::Seconds;
      return;
    }
    ++result->frames;
  }
}

// A frame-loop replay: the play head moves by dt_s; the frames it passed are due. Its last frame
// does not end the session (it can be scrubbed back).
void LiveSession::playReplay(const LiveSessionHooks& hooks, double dt_s, PollResult* result,
                             std::optional<StopReason>* reason) {
  if (player_->takeJump() && hooks.discontinuity) hooks.discontinuity();
  player_->advance(dt_s);
  TrackerFrame frame{};
  while (!*reason && player_->nextDue(&frame)) {
    frame.queued_ns = steadyNowNs();
    if (result->frames == 0) result->oldest_queued_ns = frame.queued_ns;
    if (!deliver(frame, hooks))
      *reason = StopReason::Seconds;
    else
      ++result->frames;
  }
}

std::optional<StopReason> LiveSession::stopAsked(const std::optional<SignalGuard>& signals) const {
  if (stop_requested_.load(std::memory_order_acquire)) return StopReason::Requested;
  if (signals && signals->stopRequested()) return StopReason::Signal;
  if (!player_ && acquisition_.state() == AcquisitionState::Finished && acquisition_.queued() == 0)
    return StopReason::EndOfSource;
  return std::nullopt;
}

void LiveSession::start() {
  if (started_) return;
  started_ = true;
  ended_ = false;
  stop_requested_.store(false, std::memory_order_release);
  if (!player_) acquisition_.start();
}

PollResult LiveSession::poll(const LiveSessionHooks& hooks, double dt_s) {
  PollResult result;
  if (!running()) return result;
  std::optional<StopReason> reason;
  if (player_) {
    playReplay(hooks, dt_s, &result, &reason);
  } else {
    takeEvents(hooks, &reason);
    deliverQueued(hooks, &result, &reason);
  }
  checkRecorder(hooks);
  if (!reason) reason = stopAsked(std::nullopt);
  if (reason) {
    finish(hooks, *reason != StopReason::Seconds);
    result.ended = reason;
  }
  return result;
}

void LiveSession::stop(const LiveSessionHooks& hooks) {
  if (running()) finish(hooks, true);
}

StopReason LiveSession::run(const LiveSessionHooks& hooks) {
  if (player_) throw Error(ErrorKind::Internal, "a frame-loop replay is driven by poll()");
  std::optional<SignalGuard> signals;
  if (options_.handle_signals) signals.emplace();
  started_ = false;
  start();
  std::optional<StopReason> reason;
  auto next_tick = std::chrono::steady_clock::now() + options_.tick_period;
  const auto wait_us =
      std::chrono::duration_cast<std::chrono::microseconds>(options_.wait_deadline).count();
  while (!reason) {
    // woken by a frame or the deadline; the events before it (Connected: the identity the
    // recording's header takes) are read first
    TrackerFrame frame;
    const bool have = acquisition_.waitPop(&frame, wait_us);
    takeEvents(hooks, &reason);
    if (have && !reason && !deliver(frame, hooks)) reason = StopReason::Seconds;
    PollResult ignored;
    deliverQueued(hooks, &ignored, &reason);
    checkRecorder(hooks);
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
// recording is flushed and closed (replacing one: renamed into place). A failure of the recording
// is reported as while running.
void LiveSession::finish(const LiveSessionHooks& hooks, bool within_seconds) {
  ended_ = true;
  acquisition_.stop();
  TrackerFrame frame;
  while (within_seconds && tracked() && acquisition_.tryPop(&frame))
    if (!deliver(frame, hooks)) break;
  AcquisitionEvent event;
  while (acquisition_.pollEvent(&event))
    if (hooks.event) hooks.event(event);
  if (!recorder_) return;
  recorder_->stop();
  checkRecorder(hooks);
  stopRecording();
}

}  // namespace romscope::app
