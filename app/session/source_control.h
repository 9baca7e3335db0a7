#pragma once
// Where the visualiser's frames come from, switchable at run time: the built-in emulator (the
// default), a serial port, a TCP address, or a recording. Every source is a LiveSession
// (app/session/live_session.h) that the frame loop polls (LiveSession::poll: never waits), as
// measure, record and pivot run theirs: live sources in its acquisition thread, which reconnects
// by itself; a recording loaded whole and played on the frame loop's clock so its timeline can be
// scrubbed. Recording to a file works with any source; the session writes it off the UI thread
// (RecordingWriterThread: flushed at least every 0.5 s, so a crash loses ≤ 1 s; a frame it cannot
// take is counted in recordingLost(), never dropped silently).
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/device_source.h"
#include "app/session/exam_session.h"
#include "app/session/live_session.h"
#include "core/acquisition/acquisition.h"
#include "core/io/recording.h"

namespace romscope::app {

enum class SourceKind { Emulator, Serial, Tcp, Recording };

struct SourceRequest {
  SourceKind kind = SourceKind::Emulator;
  std::string address;         // serial path, HOST:PORT, or recording path
  Joint joint = Joint::Elbow;  // the emulator's subject
  Side side = Side::Right;
  std::vector<CarrierDefinition> carriers;  // the emulator's subject wears these
  int proximal = 0, distal = 1;
  unsigned seed = 1;
  // the emulator's examiner calibrates first (ExamConfig::calibration_session, its timetable
  // ExamSimulator::schedule()); the pointer is ExamConfig::defaultPointer(), tip at the origin
  bool calibration_session = false;
  // the emulator's carriers strapped on this far off the anatomy: the emulated subject of the
  // seed, as every door serves it (core/sim/emulated_subject.h)
  double misalign_deg = kEmulatedMisalignDeg;
};
// The device the request opens (for the emulator: its subject, as openDevice serves it).
DeviceSpec deviceSpecFor(const SourceRequest& request);

// Serial ports worth offering: /dev/serial/by-id/* first, then ttyUSB*, ttyACM*.
std::vector<std::string> listSerialPorts();

struct SourceStatus {
  std::string description;  // what is open
  AcquisitionState state = AcquisitionState::Stopped;
  AcquisitionCounters counters;
  double rate_hz = 0;           // frames per second actually received
  std::string last_message;     // the latest event (connected, lost, error)
  SourceIdentity identity;      // the device connected to (kept with a saved exam)
  std::deque<std::string> log;  // recent events, newest last
};

class SourceControl {
 public:
  SourceControl() = default;
  ~SourceControl();
  SourceControl(const SourceControl&) = delete;
  SourceControl& operator=(const SourceControl&) = delete;

  // Closes what is open and opens the new source; a failure is reported in status().
  void open(const SourceRequest& request);
  void close();
  const SourceRequest& request() const { return request_; }
  bool isOpen() const { return live_ != nullptr; }

  // Frame loop: polls the live session, which moves every frame that is due into the exam
  // session (the queue is drained whole; a replay emits the frames up to its play head) and
  // returns at once. dt_s: real time since the last call.
  int drain(ExamSession* session, double dt_s);
  const SourceStatus& status() const { return status_; }
  // The frame loop feeds the session itself (a scripted subject): status shows that source.
  void showExternal(const std::string& description, std::uint64_t frames, double rate_hz);
  // queued time of the oldest frame the last drain() moved (0 when it moved none)
  std::int64_t lastDrainOldestQueuedNs() const { return drain_oldest_queued_ns_; }

  // Recording of everything received from the source open now.
  void startRecording(const std::string& path);  // throws InputError naming the file
  void stopRecording();
  bool recording() const { return live_ && live_->recordingNow(); }
  const std::string& recordingPath() const { return recording_path_; }
  std::uint64_t recordedFrames() const { return recording() ? live_->recordedFrames() : 0; }
  // frames of this recording that did not reach the file (queue full, write error)
  std::uint64_t recordingLost() const { return recording() ? live_->recordingLost() : 0; }

  // Replay control (a recording source).
  bool replaying() const { return player() != nullptr; }
  double replayDuration() const;
  double replayPosition() const { return player() ? player()->position() : 0; }
  void seek(double position_s);  // scrubbing: the session sees a discontinuity
  void setReplaySpeed(double speed);
  double replaySpeed() const { return replay_speed_; }
  void setReplayPaused(bool paused);
  bool replayPaused() const { return replay_paused_; }
  const Recording* replayRecording() const { return player() ? &player()->recording() : nullptr; }

 private:
  void note(const std::string& text);
  void noteEvent(const AcquisitionEvent& event);
  void countRate(std::int64_t host_ns);
  const RecordingPlayer* player() const { return live_ ? live_->player() : nullptr; }
  RecordingPlayer* player() { return live_ ? live_->player() : nullptr; }
  LiveSessionHooks hooksFor(ExamSession* session);

  SourceRequest request_;
  std::unique_ptr<LiveSession> live_;  // the source open now
  double replay_speed_ = 1.0;
  bool replay_paused_ = false;
  std::string recording_path_;
  SourceStatus status_;
  std::int64_t rate_window_start_ns_ = 0;
  long rate_window_frames_ = 0;
  std::int64_t drain_oldest_queued_ns_ = 0;
};

}  // namespace romscope::app
