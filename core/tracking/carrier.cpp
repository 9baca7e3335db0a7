#include "core/tracking/carrier.h"

#include <Eigen/Geometry>

namespace romscope {

std::optional<Eigen::Matrix3d> carrierFrame(std::span<const Eigen::Vector3d> markers) {
  if (markers.size() < 3) return std::nullopt;
  const Eigen::Vector3d a = markers[1] - markers[0];
  const Eigen::Vector3d b = markers[2] - markers[0];
  const double scale = std::max(a.norm(), b.norm());
  if (a.norm() < 1e-9 || scale < 1e-9) return std::nullopt;
  const Eigen::Vector3d x = a.normalized();
  const Eigen::Vector3d n = x.cross(b);
  // sin of the angle between the two edges: under ~0.5° the frame is meaningless
  if (n.norm() < 1e-2 * b.norm()) return std::nullopt;
  const Eigen::Vector3d z = n.normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

int CarrierObservation::visibleCount() const {
  int n = 0;
  for (int i = 0; i < count; ++i) n += visible[static_cast<std::size_t>(i)] ? 1 : 0;
  return n;
}

}  // namespace romscope
