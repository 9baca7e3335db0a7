#include "core/measure/neutral.h"

#include <algorithm>

#include "core/geometry/rotation.h"

namespace romscope {

void NeutralAccumulator::add(const Eigen::Matrix3d& frame, const Eigen::Matrix3d& covariance) {
  frames_.push_back(frame);
  covariance_sum_ += covariance;
}

void NeutralAccumulator::clear() {
  frames_.clear();
  covariance_sum_.setZero();
}

NeutralPose NeutralAccumulator::result() const {
  NeutralPose pose;
  if (frames_.empty()) return pose;
  pose.frames = count();
  pose.frame = meanRotation(frames_);
  // mean of N independent errors: covariance / N (the sum of covariances / N²)
  pose.covariance = covariance_sum_ / (static_cast<double>(pose.frames) * pose.frames);
  for (const auto& f : frames_)
    pose.stillness_deg =
        std::max(pose.stillness_deg, rotationAngleBetween(pose.frame, f) * kDegPerRad);
  return pose;
}

}  // namespace romscope
