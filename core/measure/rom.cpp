#include "core/measure/rom.h"

#include <cmath>

namespace romscope {

void RomCapture::add(const Eigen::Vector3d& angles, long frame, double time_s) {
  for (std::size_t k = 0; k < 3; ++k) {
    const double v = angles[static_cast<Eigen::Index>(k)];
    if (!std::isfinite(v)) continue;
    RomExtent& e = extents_[k];
    if (v < e.min_deg || e.min_frame < 0) e.min_deg = v, e.min_frame = frame, e.min_time_s = time_s;
    if (v > e.max_deg || e.max_frame < 0) e.max_deg = v, e.max_frame = frame, e.max_time_s = time_s;
  }
  ++samples_;
}

void RomCapture::merge(const RomCapture& later) {
  for (std::size_t k = 0; k < 3; ++k) {
    const RomExtent& l = later.extents_[k];
    RomExtent& e = extents_[k];
    if (l.min_frame >= 0 && (l.min_deg < e.min_deg || e.min_frame < 0))
      e.min_deg = l.min_deg, e.min_frame = l.min_frame, e.min_time_s = l.min_time_s;
    if (l.max_frame >= 0 && (l.max_deg > e.max_deg || e.max_frame < 0))
      e.max_deg = l.max_deg, e.max_frame = l.max_frame, e.max_time_s = l.max_time_s;
  }
  samples_ += later.samples_;
}

}  // namespace romscope
