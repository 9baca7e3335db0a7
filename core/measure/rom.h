#pragma once
// ROM capture: the minimum and maximum of each angle and where they occurred.
#include <array>
#include <limits>

#include <Eigen/Core>

namespace romscope {

struct RomExtent {
  double min_deg = std::numeric_limits<double>::infinity();
  double max_deg = -std::numeric_limits<double>::infinity();
  long min_frame = -1, max_frame = -1;
  double min_time_s = 0, max_time_s = 0;
  bool empty() const { return min_frame < 0; }
  double range_deg() const { return empty() ? 0.0 : max_deg - min_deg; }
};

class RomCapture {
 public:
  void reset() { *this = RomCapture{}; }
  void add(const Eigen::Vector3d& angles_deg, long frame, double time_s);
  // The capture of frames that came after this one's, as if they had been added here: an
  // extreme reached again later keeps its first frame, as add() keeps it.
  void merge(const RomCapture& later);
  const std::array<RomExtent, 3>& extents() const { return extents_; }
  long samples() const { return samples_; }

 private:
  std::array<RomExtent, 3> extents_{};
  long samples_ = 0;
};

}  // namespace romscope
