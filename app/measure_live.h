#pragma once
// measure's side of the live session: what it does with each event and frame (the neutral
// capture, the CSV rows, the OpenIGTLink stream, the status line) and the summary at the end.
// The loop itself is LiveSession's (app/session): measure only supplies the hooks.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/measure_stream.h"
#include "app/session/live_session.h"
#include "core/measure/angle_csv.h"
#include "core/measure/calibration_fit.h"

namespace romscope::app {

// The status line on stderr: rewritten in place on a terminal, one line each otherwise.
class LiveStatus {
 public:
  explicit LiveStatus(bool tty) : tty_(tty) {}
  void show(const std::string& line);
  void message(const std::string& text);  // "romscope measure: text" on a line of its own
  void end();

 private:
  bool tty_;
  bool shown_ = false;
};

struct MeasureLoopSetup {
  const MeasureOptions* options = nullptr;
  std::FILE* out = nullptr;         // the CSV (stdout, a file or /dev/null)
  MeasureStream* stream = nullptr;  // --igtl, or null
  TrialSpec trial;                  // the trial to start once the neutral is there
  std::string zero_text;            // "zero = ...": read at once, without a neutral capture
  // with --calibration: its residual gate on the first frames in view; a calibration that does
  // not fit the carriers seen ends the run (CalibrationError) before any angle is trusted
  std::optional<CalibrationFitCheck> calibration_fit;
};

class MeasureLoop {
 public:
  MeasureLoop(LiveSession& session, MeasureLoopSetup setup);
  LiveSessionHooks hooks();
  // After the run: the rows held back for a neutral that never came, the final flush, the
  // counters. false when the CSV could not be written (the exam is still saved).
  bool finish();
  LiveStatus& status() { return status_; }
  const std::string& startedAt() const { return started_at_; }
  std::size_t neutralFramesHeld() const { return neutral_frames_.size(); }

 private:
  void onEvent(const AcquisitionEvent& event);
  void onFirstFrame(const TrackerFrame& frame);
  void onFrame(const TrackerFrame& frame);
  void onTick();
  void process(const TrackerFrame& frame);
  void checkCalibrationFit(const AngleFrame& angles, const TrackerFrame& frame);
  void beginTrial();
  void updateRate();
  std::string statusLine() const;

  LiveSession& session_;
  ExamRun& run_;
  FrameObserver& observer_;
  MeasureLoopSetup setup_;
  AngleCsvWriter csv_;
  LiveStatus status_;
  bool two_carrier_;
  std::vector<CarrierObservation> obs_;
  std::vector<TrackerFrame> neutral_frames_;  // written once the neutral exists
  std::string started_at_;
  bool csv_ok_ = true;  // false after a write error: the exam is still saved, the exit is 1
  long rows_ = 0, valid_ = 0, rate_n_ = 0;
  int last_markers_ = 0;
  double rate_ = 0;
  std::int64_t rate_t_ = 0, last_host_ns_ = 0;
};

}  // namespace romscope::app
