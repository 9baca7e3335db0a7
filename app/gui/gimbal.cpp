#include "app/gui/gimbal.h"

#include <algorithm>
#include <cmath>

namespace romscope::app {
namespace {

glm::dvec3 unit(int axis_letter) {
  glm::dvec3 e(0.0);
  e[axis_letter] = 1.0;
  return e;
}

}  // namespace

glm::dmat3 axisRotationDeg(int axis_letter, double angle_deg) {
  const double a = angle_deg * 3.14159265358979323846 / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  const int i = (axis_letter + 1) % 3, j = (axis_letter + 2) % 3;
  glm::dmat3 r(1.0);  // columns: r[col][row]
  r[i][i] = c;
  r[j][j] = c;
  r[i][j] = s;   // e_i turns towards e_j
  r[j][i] = -s;  // e_j towards −e_i
  return r;
}

GimbalRings gimbalRings(const std::array<int, 3>& axes, const glm::dvec3& angles_deg) {
  GimbalRings g;
  glm::dmat3 outside(1.0);  // the frame the ring turns in: the fixed frame for the outer ring
  for (std::size_t k = 0; k < 3; ++k) {
    const int a = axes[k];
    const glm::dmat3 turned = outside * axisRotationDeg(a, angles_deg[static_cast<int>(k)]);
    GimbalRing& ring = g.rings[k];
    ring.axis_letter = a;
    ring.axis = glm::vec3(outside * unit(a));  // its own turn leaves its axis where it was
    ring.frame = glm::mat3(turned);
    ring.spoke = glm::vec3(turned * unit((a + 1) % 3));
    outside = turned;
  }
  const double alignment = std::clamp(
      std::abs(glm::dot(glm::dvec3(g.rings[0].axis), glm::dvec3(g.rings[2].axis))), 0.0, 1.0);
  g.margin_deg = std::acos(alignment) * 180.0 / 3.14159265358979323846;
  g.near_lock = g.margin_deg < kGimbalNearLockDeg;
  g.locked = g.margin_deg < kGimbalLockDeg;
  return g;
}

}  // namespace romscope::app
