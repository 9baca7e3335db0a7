#pragma once
// The one replay door: a recording played back on a play head that the caller moves — by real
// time (the command line's RecordingSource, inside the acquisition thread) or by the frame
// loop's dt with pause, speed and scrubbing (the visualiser's timeline). Frames come out in
// order, each once, when the play head reaches their recorded host time.
#include <cstddef>

#include "core/io/recording.h"

namespace romscope {

class RecordingPlayer {
 public:
  explicit RecordingPlayer(Recording recording);

  const Recording& recording() const { return recording_; }
  double duration() const;  // first to last frame's host time, seconds
  double position() const { return position_s_; }
  std::size_t played() const { return next_; }  // frames handed out since the start or a seek
  bool finished() const { return next_ >= recording_.frames.size(); }

  // The play head: moved by dt_s of real time × speed (nothing while paused), or set to an
  // absolute position; both clamp to [0, duration]. Neither hands frames out: nextDue() does.
  void advance(double dt_s);
  void advanceTo(double position_s);
  void setSpeed(double speed) { speed_ = speed; }
  double speed() const { return speed_; }
  void setPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }

  // The next frame at or before the play head; false when none is due yet (or at the end).
  bool nextDue(TrackerFrame* frame);

  // Scrubbing: the play head jumps to position_s and replay resumes lead_in_s before it, so the
  // plots show the moments leading up to it. takeJump() is true once after each seek: the
  // consumer's state (neutral window, ROM, plots) sees a discontinuity.
  void seek(double position_s, double lead_in_s = 2.0);
  bool takeJump();

 private:
  double frameTime(std::size_t i) const;  // seconds from the first frame

  Recording recording_;
  std::size_t next_ = 0;
  double position_s_ = 0;
  double speed_ = 1.0;
  bool paused_ = false;
  bool jumped_ = false;
};

}  // namespace romscope
