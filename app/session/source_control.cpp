#include "app/session/source_control.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>

#include "core/acquisition/recording_source.h"
#include "core/io/input_error.h"

namespace romscope::app {
std::vector<std::string> listSerialPorts() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::error_code ec;
  if (fs::is_directory("/dev/serial/by-id", ec))
    for (const auto& e : fs::directory_iterator("/dev/serial/by-id", ec)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  std::vector<std::string> tty;
  for (const auto& e : fs::directory_iterator("/dev", ec)) {
    const std::string name = e.path().filename();
    if (name.rfind("ttyUSB", 0) == 0 || name.rfind("ttyACM", 0) == 0) tty.push_back(e.path());
  }
  std::sort(tty.begin(), tty.end());
  out.insert(out.end(), tty.begin(), tty.end());
  return out;
}

SourceControl::~SourceControl() {
  close();
}

void SourceControl::note(const std::string& text) {
  status_.last_message = text;
  status_.log.push_back(text);
  while (status_.log.size() > 8) status_.log.pop_front();
}

void SourceControl::close() {
  stopRecording();  // flushed: nothing recorded is lost when the source changes
  if (live_) live_->stop({});
  live_.reset();  // stops the emulator after the thread that talks to it
  status_.state = AcquisitionState::Stopped;
  status_.rate_hz = 0;
}

// The emulator's subject: the one seeded subject every door builds (DeviceSpec, core/sim).
DeviceSpec deviceSpecFor(const SourceRequest& request) {
  DeviceSpec spec;
  switch (request.kind) {
    case SourceKind::Emulator:
      spec.device = "sim";
      break;
    case SourceKind::Serial:
      spec.device = request.address;
      break;
    case SourceKind::Tcp:
      spec.device =
          request.address.rfind("tcp://", 0) == 0 ? request.address : "tcp://" + request.address;
      break;
    case SourceKind::Recording:
      break;
  }
  spec.joint = request.joint;
  spec.side = request.side;
  spec.seed = request.seed;
  spec.sim_calibration_session =
      request.kind == SourceKind::Emulator && request.calibration_session;
  spec.misalign_deg = request.kind == SourceKind::Emulator ? request.misalign_deg : 0;
  const auto n = static_cast<int>(request.carriers.size());
  if (request.kind == SourceKind::Emulator && n >= 2 && request.proximal >= 0 &&
      request.proximal < n && request.distal >= 0 && request.distal < n) {
    spec.sim_proximal = request.carriers[static_cast<std::size_t>(request.proximal)];
    spec.sim_distal = request.carriers[static_cast<std::size_t>(request.distal)];
  }
  return spec;
}

namespace {

// The visualiser's session: the frame loop polls it; the window handles the signals; the UI
// thread never allocates for the recording; a tracker not there yet is retried.
LiveSessionOptions frameLoopOptions() {
  LiveSessionOptions options;
  options.handle_signals = false;
  options.end_without_device = false;
  options.recording_when_full = WhenQueueFull::CountLost;
  return options;
}

}  // namespace

void SourceControl::open(const SourceRequest& request) {
  close();
  request_ = request;
  status_ = SourceStatus{};
  rate_window_frames_ = 0;
  try {
    if (request.kind == SourceKind::Recording) {
      Recording recording = readRecording(request.address);
      if (recording.frames.empty())
        throw InputError(request.address, "the recording holds no frames");
      status_.description = "recording " + request.address;
      status_.identity = recordingIdentity(recording.header);
      const bool truncated = recording.truncated;
      live_ = std::make_unique<LiveSession>(std::move(recording), status_.description,
                                            frameLoopOptions());
      player()->setSpeed(replay_speed_);
      replay_paused_ = false;
      live_->start();
      status_.state = AcquisitionState::Tracking;
      note(status_.description + (truncated ? " (truncated at the end)" : ""));
      return;
    }
    live_ = std::make_unique<LiveSession>(openDevice(deviceSpecFor(request)), frameLoopOptions());
    status_.description = live_->description();
    live_->start();
    note("connecting to " + live_->description());
  } catch (const std::exception& e) {
    live_.reset();
    status_.state = AcquisitionState::Stopped;
    note(e.what());
  }
}

void SourceControl::countRate(std::int64_t host_ns) {
  if (rate_window_frames_ == 0) rate_window_start_ns_ = host_ns;
  ++rate_window_frames_;
  const double span = static_cast<double>(host_ns - rate_window_start_ns_) * 1e-9;
  if (span >= 1.0) {
    status_.rate_hz = static_cast<double>(rate_window_frames_ - 1) / span;
    rate_window_frames_ = 1;
    rate_window_start_ns_ = host_ns;
  }
}

void SourceControl::showExternal(const std::string& description, std::uint64_t frames,
                                 double rate_hz) {
  status_.description = description;
  status_.identity = {"romscope emulator (scripted, in-process)", "", ""};
  status_.state = AcquisitionState::Tracking;
  status_.counters.frames = frames;
  status_.rate_hz = rate_hz;
}

void SourceControl::noteEvent(const AcquisitionEvent& event) {
  switch (event.kind) {
    case AcquisitionEvent::Kind::Connected:
      note("tracking: " + event.text);
      status_.identity = event.identity;
      if (request_.kind == SourceKind::Emulator)
        status_.identity.model = "romscope emulator (" + status_.identity.model + ")";
      break;
    case AcquisitionEvent::Kind::Lost:
      note("link lost (" + event.text + "); reconnecting");
      break;
    case AcquisitionEvent::Kind::Error:
      note(event.text);
      break;
    case AcquisitionEvent::Kind::Finished:
      note("source finished");
      break;
  }
}

LiveSessionHooks SourceControl::hooksFor(ExamSession* session) {
  LiveSessionHooks hooks;
  hooks.event = [this](const AcquisitionEvent& e) { noteEvent(e); };
  hooks.frame = [this, session](const TrackerFrame& f) {
    session->process(f);
    countRate(f.host_time_ns);
  };
  hooks.discontinuity = [session] { session->discontinuity(); };
  // what was flushed before the error stays on disk; the rest is counted, then reported
  hooks.recording_failed = [this](const std::string& text) { note(text); };
  return hooks;
}

int SourceControl::drain(ExamSession* session, double dt_s) {
  drain_oldest_queued_ns_ = 0;
  if (!live_) return 0;
  const PollResult polled = live_->poll(hooksFor(session), dt_s);
  drain_oldest_queued_ns_ = polled.oldest_queued_ns;
  if (polled.ended) note(std::string("source ended: ") + stopReasonName(*polled.ended));
  if (const RecordingPlayer* p = player()) {
    status_.state = p->finished() ? AcquisitionState::Finished : AcquisitionState::Tracking;
    status_.counters.frames = p->played();
  } else {
    status_.state = live_->acquisition().state();
    status_.counters = live_->acquisition().counters();
  }
  return polled.frames;
}

void SourceControl::startRecording(const std::string& path) {
  if (!live_) throw InputError(path, "no source is open to record from");
  live_->startRecording(path);
  recording_path_ = path;
  note("recording to " + path);
}

void SourceControl::stopRecording() {
  if (!recording()) return;
  const RecordingSummary s = live_->stopRecording();  // writes what is queued, flushes, joins
  std::string text = "recorded " + std::to_string(s.written) + " frames to " + s.path;
  if (s.lost > 0) text += " (" + std::to_string(s.lost) + " lost)";
  if (!s.error.empty()) text += ": " + s.error;
  note(text);
}

double SourceControl::replayDuration() const {
  return player() ? player()->duration() : 0;
}

// scrubbing: replay resumes 2 s before the target so the plots show the moments leading up to it
void SourceControl::seek(double position_s) {
  if (RecordingPlayer* p = player()) p->seek(position_s, 2.0);
}

void SourceControl::setReplaySpeed(double speed) {
  replay_speed_ = speed;
  if (RecordingPlayer* p = player()) p->setSpeed(speed);
}

void SourceControl::setReplayPaused(bool paused) {
  replay_paused_ = paused;
  if (RecordingPlayer* p = player()) p->setPaused(paused);
}

}  // namespace romscope::app
