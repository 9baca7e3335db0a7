#pragma once
// The emulator's subject in-process on a virtual clock: each call advances exam time by what the
// caller says and hands over the tracker frames of that interval. Screenshots and UI tests use it
// so that frame N always shows the same moment of the same exam, whatever the machine's speed.
#include <cstdint>

#include "app/session/exam_session.h"
#include "core/sim/exam_model.h"

namespace romscope::app {

// The tracker's record of one simulated frame: its strays, as a Polaris reports them.
TrackerFrame trackerFrameFromSim(const SimFrame& sim, std::int64_t host_time_ns);

class ScriptedExam {
 public:
  explicit ScriptedExam(ExamConfig config);
  // Feeds every frame with time ≤ until_s into the session (the exam repeats at its end).
  int feedUntil(double until_s, ExamSession* session);
  double time() const { return time_s_; }

 private:
  ExamConfig config_;
  ExamSimulator sim_;
  SimFrame pending_;
  bool has_pending_ = false;
  double offset_s_ = 0;  // exam time of earlier repeats
  // the tracker's frame counter runs on across repeats (a Polaris counts 60 Hz ticks in 32 bits;
  // a repeat of the exam is not a reset of the device)
  std::uint32_t frame_offset_ = 0;
  double time_s_ = 0;
};

}  // namespace romscope::app
