#pragma once
// Where the visualiser's frames come from, switchable at run time: the built-in emulator (the
// default), a serial port, a TCP address, or a recording. Live sources run in the acquisition
// thread, which reconnects by itself; a recording is loaded whole and played from the frame loop
// so its timeline can be scrubbed. Recording to a file works with any live source; the file is
// written off the UI thread (RecordingWriterThread: flushed at least every 0.5 s, so a crash loses
// ≤ 1 s; a frame it cannot take is counted in recordingLost(), never dropped silently).
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/device_source.h"
#include "app/session/exam_session.h"
#include "core/acquisition/acquisition.h"
#include "core/acquisition/recording_player.h"
#include "core/acquisition/recording_source.h"
#include "core/acquisition/recording_writer_thread.h"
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
  double misalign_deg = 0;  // the emulator's carriers strapped on this far off the anatomy
};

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
  bool isOpen() const { return acquisition_ != nullptr || replay_.has_value(); }

  // Frame loop: moves every frame that is due into the session (the queue is drained whole; a
  // replay emits the frames up to its play head). dt_s: real time since the last call.
  int drain(ExamSession* session, double dt_s);
  const SourceStatus& status() const { return status_; }
  // The frame loop feeds the session itself (a scripted subject): status shows that source.
  void showExternal(const std::string& description, std::uint64_t frames, double rate_hz);
  // queued time of the oldest frame the last drain() moved (0 when it moved none)
  std::int64_t lastDrainOldestQueuedNs() const { return drain_oldest_queued_ns_; }

  // Recording of everything received from a live source.
  void startRecording(const std::string& path);  // throws InputError naming the file
  void stopRecording();
  bool recording() const { return recorder_ != nullptr; }
  const std::string& recordingPath() const { return recording_path_; }
  std::uint64_t recordedFrames() const { return recorder_ ? recorder_->written() : 0; }
  // frames of this recording that did not reach the file (queue full, write error)
  std::uint64_t recordingLost() const { return recorder_ ? recorder_->lost() : 0; }

  // Replay control (a recording source).
  bool replaying() const { return replay_.has_value(); }
  double replayDuration() const;
  double replayPosition() const { return replay_ ? replay_->position() : 0; }
  void seek(double position_s);  // scrubbing: the session sees a discontinuity
  void setReplaySpeed(double speed);
  double replaySpeed() const { return replay_speed_; }
  void setReplayPaused(bool paused);
  bool replayPaused() const { return replay_paused_; }
  const Recording* replayRecording() const { return replay_ ? &replay_->recording() : nullptr; }

 private:
  void note(const std::string& text);
  void countRate(std::int64_t host_ns);

  SourceRequest request_;
  DeviceSource device_;
  std::unique_ptr<AcquisitionThread> acquisition_;
  std::optional<RecordingPlayer> replay_;  // the one replay door, as the CLI's RecordingSource
  double replay_speed_ = 1.0;
  bool replay_paused_ = false;
  std::unique_ptr<RecordingWriterThread> recorder_;
  std::string recording_path_;
  SourceStatus status_;
  std::int64_t rate_window_start_ns_ = 0;
  long rate_window_frames_ = 0;
  std::int64_t drain_oldest_queued_ns_ = 0;
};

}  // namespace romscope::app
