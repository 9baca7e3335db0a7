#pragma once
// The one stillness rule of romscope: the neutral pose is the mean of a window of
// `window_s` seconds in which the rotation stays within `limit_deg` of the window's first frame;
// more motion restarts the window. The visualiser, measure, demo and replay all use it.
#include <optional>

#include <Eigen/Core>

namespace romscope {

struct StillnessRule {
  double window_s = 2.0;
  double limit_deg = 1.5;
};

class StillnessWindow {
 public:
  explicit StillnessWindow(StillnessRule rule = {}) : rule_(rule) {}
  enum class Step { Started, Continued, Restarted, Complete };
  // One valid frame of what the neutral stands for (the joint rotation Cpᵀ·Cd with two carriers,
  // the distal carrier's frame with one). Started/Restarted: the caller begins a new mean.
  Step add(const Eigen::Matrix3d& rotation, double time_s);
  void reset();
  double progress(double time_s) const;  // 0..1 of the window
  double motionDeg() const { return motion_deg_; }
  const StillnessRule& rule() const { return rule_; }

 private:
  StillnessRule rule_;
  std::optional<Eigen::Matrix3d> reference_;
  double start_s_ = 0;
  double motion_deg_ = 0;
};

}  // namespace romscope
