#pragma once
// Closed primitive shells for the humanoid (docs/humanoid.md §5.4): a lofted tube with rounded end
// caps covers capsules, tapered limbs, superelliptic torso sections, ellipsoids, the flattened
// hand and the rounded-box foot. Triangles are clockwise seen from outside (the MD5 convention;
// assimp reverses them to counter-clockwise).
#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace romscope::render {

struct ShellVertex {
  glm::dvec3 position{0.0};
  glm::dvec2 uv{0.0};  // u around, v along (0 at the start pole), GL orientation
};

struct Shell {
  std::vector<ShellVertex> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Cross-section at a distance s along the body: half extents along u and v, centre shifted
// along v. Sections between stations are interpolated linearly.
struct LoftStation {
  double s = 0;
  double a = 0;
  double b = 0;
  double v_shift = 0;
};

struct LoftSpec {
  glm::dvec3 start{0.0};
  glm::dvec3 axis{0, 0, 1};  // unit; the body runs from start to start + length·axis
  glm::dvec3 u{1, 0, 0};     // unit, ⟂ axis; v = axis × u
  double length = 0;
  std::vector<LoftStation> stations;  // at least one
  double cap_start = 0;               // how far the caps reach beyond the body's ends
  double cap_end = 0;
  double section_exponent = 2;  // superellipse exponent of the sections (2 = ellipse)
  double cap_exponent = 2;      // 2 = elliptical caps, larger = boxier
  int radial = 20;
  double ring_spacing = 0.015;  // along the body (m)
  int cap_rings = 6;            // rings per cap, the pole included
};

Shell loftShell(const LoftSpec& spec);
Shell sphereShell(const glm::dvec3& centre, double radius, int radial, int cap_rings);

// Loft along the segment from `from` to `to`, tapering r0 → r1, hemispherical caps.
LoftSpec capsuleSpec(const glm::dvec3& from, const glm::dvec3& to, double r0, double r1, int radial,
                     double ring_spacing);

}  // namespace romscope::render
