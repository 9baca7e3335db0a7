#include "core/exam/stillness.h"

#include <algorithm>

#include "core/geometry/rotation.h"

namespace romscope {

StillnessWindow::Step StillnessWindow::add(const Eigen::Matrix3d& rotation, double time_s) {
  if (!reference_) {
    reference_ = rotation;
    start_s_ = time_s;
    motion_deg_ = 0;
    return Step::Started;
  }
  motion_deg_ = rotationAngleBetween(*reference_, rotation) * kDegPerRad;
  if (motion_deg_ > rule_.limit_deg) {  // moved: the window starts again from this frame
    reference_ = rotation;
    start_s_ = time_s;
    motion_deg_ = 0;
    return Step::Restarted;
  }
  return time_s - start_s_ >= rule_.window_s ? Step::Complete : Step::Continued;
}

void StillnessWindow::reset() {
  reference_.reset();
  start_s_ = 0;
  motion_deg_ = 0;
}

double StillnessWindow::progress(double time_s) const {
  if (!reference_) return 0.0;
  if (!(rule_.window_s > 0)) return 1.0;
  return std::clamp((time_s - start_s_) / rule_.window_s, 0.0, 1.0);
}

}  // namespace romscope
