#pragma once
// The Euler/Cardan decomposition as three nested gimbal rings, for teaching: plain glm, no core
// types, so the geometry is testable without a window.
//
// For the intrinsic sequence R = R_a0(θ0)·R_a1(θ1)·R_a2(θ2) ring k turns about axis a_k of the
// ring outside it: the outer ring (k = 0) about the fixed frame's a0, the middle ring about the
// outer ring's a1, the inner ring about the middle ring's a2. Each ring is drawn as a circle
// perpendicular to its axis with a spoke showing how far it has turned. As the middle angle
// reaches its singular value (±90° for Cardan, 0° or 180° for proper Euler sequences) the inner
// ring's axis lines up with the outer ring's: the two rings lie in one plane and one rotation is
// lost — gimbal lock, there to be seen.
#include <array>
#include <glm/glm.hpp>

namespace romscope::app {

struct GimbalRing {
  int axis_letter = 0;       // 0 = X, 1 = Y, 2 = Z: the axis it turns about
  glm::vec3 axis{1, 0, 0};   // that axis in the fixed (proximal) frame: the circle's normal
  glm::mat3 frame{1.0f};     // the ring's orientation after its own turn: R_a0 … R_ak
  glm::vec3 spoke{0, 1, 0};  // a direction in the ring's plane that turns with it
};

inline constexpr double kGimbalNearLockDeg = 15.0;  // the middle ring warns inside this margin
inline constexpr double kGimbalLockDeg = 1.0;       // and counts as locked inside this one

struct GimbalRings {
  std::array<GimbalRing, 3> rings;  // outer, middle, inner
  double margin_deg = 90.0;         // angle between the inner and outer rings' axes (0: locked)
  bool near_lock = false;           // margin below kGimbalNearLockDeg
  bool locked = false;              // margin below kGimbalLockDeg
};

// axes: the sequence's letters (0 = X, 1 = Y, 2 = Z); angles_deg: θ0, θ1, θ2.
GimbalRings gimbalRings(const std::array<int, 3>& axes, const glm::dvec3& angles_deg);

// The rotation of angle_deg about the unit axis letter (right-handed).
glm::dmat3 axisRotationDeg(int axis_letter, double angle_deg);

}  // namespace romscope::app
