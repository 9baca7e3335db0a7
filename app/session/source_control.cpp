#include "app/session/source_control.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>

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
  if (acquisition_) acquisition_->stop();
  acquisition_.reset();
  device_ = DeviceSource{};  // stops the emulator after the thread that talks to it
  replay_.reset();
  status_.state = AcquisitionState::Stopped;
  status_.rate_hz = 0;
}

void SourceControl::open(const SourceRequest& request) {
  close();
  request_ = request;
  status_ = SourceStatus{};
  rate_window_frames_ = 0;
  try {
    if (request.kind == SourceKind::Recording) {
      Recording recording = readRecording(request.address);
      if (recording.frames.empty())
        throw std::runtime_error(request.address + ": the recording holds no frames");
      status_.description = "recording " + request.address;
      status_.identity = recordingIdentity(recording.header);
      const bool truncated = recording.truncated;
      replay_.emplace(std::move(recording));
      replay_->setSpeed(replay_speed_);
      replay_paused_ = false;
      status_.state = AcquisitionState::Tracking;
      note(status_.description + (truncated ? " (truncated at the end)" : ""));
      return;
    }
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
    device_ = openDevice(spec);
    status_.description = device_.description;
    acquisition_ = std::make_unique<AcquisitionThread>(device_.factory);
    acquisition_->start();
    note("connecting to " + device_.description);
  } catch (const std::exception& e) {
    acquisition_.reset();
    device_ = DeviceSource{};
    replay_.reset();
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

int SourceControl::drain(ExamSession* session, double dt_s) {
  int n = 0;
  drain_oldest_queued_ns_ = 0;
  if (replay_) {
    RecordingPlayer& player = *replay_;
    if (player.takeJump()) session->discontinuity();
    player.advance(dt_s);
    TrackerFrame f{};
    while (player.nextDue(&f)) {
      f.queued_ns = steadyNowNs();
      session->process(f);
      countRate(f.host_time_ns);
      ++n;
    }
    status_.state = player.finished() ? AcquisitionState::Finished : AcquisitionState::Tracking;
    status_.counters.frames = player.played();
    return n;
  }
  if (!acquisition_) return 0;
  AcquisitionEvent event;
  while (acquisition_->pollEvent(&event)) {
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
  TrackerFrame f;
  while (acquisition_->tryPop(&f)) {
    if (n == 0) drain_oldest_queued_ns_ = f.queued_ns;
    if (recorder_) recorder_->push(f);  // never blocks; the writer thread writes and flushes
    session->process(f);
    countRate(f.host_time_ns);
    ++n;
  }
  if (recorder_ && recorder_->failed()) {
    // what was flushed before the error stays on disk; the rest is counted, then reported
    recorder_->stop();
    note(recorder_->error() + " (" + std::to_string(recorder_->written()) + " frames written, " +
         std::to_string(recorder_->lost()) + " lost; recording stopped)");
    recorder_.reset();
  }
  status_.state = acquisition_->state();
  status_.counters = acquisition_->counters();
  return n;
}

void SourceControl::startRecording(const std::string& path) {
  SourceIdentity id = status_.identity;
  if (status_.rate_hz > 0) id.rate_hz = status_.rate_hz;  // the rate measured here
  recorder_ =
      std::make_unique<RecordingWriterThread>(path, recordingHeaderFor(status_.description, id));
  recording_path_ = path;
  note("recording to " + path);
}

void SourceControl::stopRecording() {
  if (!recorder_) return;
  recorder_->stop();  // writes what is queued, flushes, joins
  std::string text =
      "recorded " + std::to_string(recorder_->written()) + " frames to " + recording_path_;
  if (recorder_->lost() > 0) text += " (" + std::to_string(recorder_->lost()) + " lost)";
  if (recorder_->failed()) text += ": " + recorder_->error();
  note(text);
  recorder_.reset();
}

double SourceControl::replayDuration() const {
  return replay_ ? replay_->duration() : 0;
}

// scrubbing: replay resumes 2 s before the target so the plots show the moments leading up to it
void SourceControl::seek(double position_s) {
  if (replay_) replay_->seek(position_s, 2.0);
}

void SourceControl::setReplaySpeed(double speed) {
  replay_speed_ = speed;
  if (replay_) replay_->setSpeed(speed);
}

void SourceControl::setReplayPaused(bool paused) {
  replay_paused_ = paused;
  if (replay_) replay_->setPaused(paused);
}

}  // namespace romscope::app
