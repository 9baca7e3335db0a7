#pragma once
// Neutral-pose capture: the mean carrier orientation over a still window
// (docs/architecture.md §5.3: C0, Cp0, Cd0 are the mean of a still window, not a single frame).
#include <vector>

#include <Eigen/Core>

namespace romscope {

struct NeutralPose {
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();   // mean carrier frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // body-frame rad² of that mean
  int frames = 0;                                        // frames averaged
  // largest deviation of a frame from the mean (motion in the window); in two-carrier mode the
  // pipeline reports the joint's (relative) stillness here
  double stillness_deg = 0;
  bool valid() const { return frames > 0; }
};

class NeutralAccumulator {
 public:
  // frame: the carrier frame of one valid frame; covariance: its body-frame covariance (rad²)
  void add(const Eigen::Matrix3d& frame, const Eigen::Matrix3d& covariance);
  NeutralPose result() const;
  int count() const { return static_cast<int>(frames_.size()); }
  void clear();

 private:
  std::vector<Eigen::Matrix3d> frames_;
  Eigen::Matrix3d covariance_sum_ = Eigen::Matrix3d::Zero();
};

}  // namespace romscope
