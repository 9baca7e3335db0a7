#include "core/tracking/carrier.h"

#include <Eigen/Geometry>

#include "core/error/error.h"

namespace romscope {

std::optional<std::string> carrierDefinitionProblem(const CarrierDefinition& carrier) {
  const auto& m = carrier.markers_mm;
  if (m.size() < 3 || m.size() > static_cast<std::size_t>(kMaxCarrierMarkers))
    return "has " + std::to_string(m.size()) + " markers; a carrier needs at least 3 and at most " +
           std::to_string(kMaxCarrierMarkers);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!m[i].allFinite()) return "has a non-finite coordinate in marker " + std::to_string(i + 1);
  if (!carrierFrame(m))
    return "has markers 1, 2 and 3 collinear or coincident; the carrier frame (from the first "
           "three markers) is undefined";
  return std::nullopt;
}

void requireTrackableCarrier(const CarrierDefinition& carrier, const std::string& source) {
  if (const auto problem = carrierDefinitionProblem(carrier))
    throw Error(ErrorKind::Input, source, "carrier \"" + carrier.name + "\" " + *problem);
}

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
