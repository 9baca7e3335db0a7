#include "core/acquisition/recording_player.h"

#include <algorithm>
#include <cstdint>

namespace romscope {

RecordingPlayer::RecordingPlayer(Recording recording) : recording_(std::move(recording)) {}

double RecordingPlayer::frameTime(std::size_t i) const {
  // divided, not multiplied by 1e-9: whole seconds of nanoseconds give exact seconds
  return static_cast<double>(recording_.frames[i].host_time_ns -
                             recording_.frames.front().host_time_ns) /
         1e9;
}

double RecordingPlayer::duration() const {
  return recording_.frames.empty() ? 0.0 : frameTime(recording_.frames.size() - 1);
}

void RecordingPlayer::advance(double dt_s) {
  if (!paused_) advanceTo(position_s_ + dt_s * speed_);
}

void RecordingPlayer::advanceTo(double position_s) {
  position_s_ = std::clamp(position_s, 0.0, duration());
}

bool RecordingPlayer::nextDue(TrackerFrame* frame) {
  if (finished() || frameTime(next_) > position_s_) return false;
  *frame = recording_.frames[next_++];
  return true;
}

void RecordingPlayer::seek(double position_s, double lead_in_s) {
  advanceTo(position_s);
  if (recording_.frames.empty()) return;
  const std::int64_t from = recording_.frames.front().host_time_ns +
                            static_cast<std::int64_t>((position_s_ - lead_in_s) * 1e9);
  const auto it =
      std::lower_bound(recording_.frames.begin(), recording_.frames.end(), from,
                       [](const TrackerFrame& f, std::int64_t t) { return f.host_time_ns < t; });
  next_ = static_cast<std::size_t>(it - recording_.frames.begin());
  jumped_ = true;
}

bool RecordingPlayer::takeJump() {
  const bool jumped = jumped_;
  jumped_ = false;
  return jumped;
}

}  // namespace romscope
