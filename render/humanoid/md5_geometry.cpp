#include "render/humanoid/md5_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace romscope::render {
namespace {

// Signed |c|^(2/n): the superellipse parametrisation (n = 2 gives the plain circle).
double superPow(double c, double exponent) {
  const double m = std::pow(std::abs(c), 2.0 / exponent);
  return c < 0 ? -m : m;
}

LoftStation sectionAt(const std::vector<LoftStation>& stations, double s) {
  if (s <= stations.front().s) return stations.front();
  if (s >= stations.back().s) return stations.back();
  auto hi = std::upper_bound(stations.begin(), stations.end(), s,
                             [](double x, const LoftStation& st) { return x < st.s; });
  const LoftStation& b = *hi;
  const LoftStation& a = *(hi - 1);
  const double t = (s - a.s) / (b.s - a.s);
  return {s, a.a + t * (b.a - a.a), a.b + t * (b.b - a.b), a.v_shift + t * (b.v_shift - a.v_shift)};
}

// One ring of the loft: axial position s (may lie on a cap, beyond the body) and a scale of the
// section taken at the clamped s.
struct Ring {
  double s;
  double scale;
};

}  // namespace

Shell loftShell(const LoftSpec& spec) {
  const glm::dvec3 v_axis = glm::cross(spec.axis, spec.u);
  std::vector<Ring> rings;
  const double half_pi = std::numbers::pi / 2;
  // start cap, from just after the pole towards the body (the pole is added separately)
  for (int k = spec.cap_rings - 1; k >= 1; --k) {
    const double phi = half_pi * k / spec.cap_rings;
    rings.push_back({-spec.cap_start * superPow(std::sin(phi), spec.cap_exponent),
                     superPow(std::cos(phi), spec.cap_exponent)});
  }
  const int body =
      spec.length > 0
          ? std::max(2, static_cast<int>(std::ceil(spec.length / spec.ring_spacing)) + 1)
          : 1;
  for (int k = 0; k < body; ++k)
    rings.push_back({body == 1 ? 0.0 : spec.length * k / (body - 1), 1.0});
  for (int k = 1; k < spec.cap_rings; ++k) {
    const double phi = half_pi * k / spec.cap_rings;
    rings.push_back({spec.length + spec.cap_end * superPow(std::sin(phi), spec.cap_exponent),
                     superPow(std::cos(phi), spec.cap_exponent)});
  }
  const double s_min = -spec.cap_start;
  const double s_max = spec.length + spec.cap_end;
  auto along = [&](double s) { return (s - s_min) / (s_max - s_min); };

  Shell shell;
  auto pole = [&](double s) {
    const LoftStation st = sectionAt(spec.stations, std::clamp(s, 0.0, spec.length));
    shell.vertices.push_back(
        {spec.start + spec.axis * s + v_axis * st.v_shift, glm::dvec2(0.5, along(s))});
  };
  const int n = spec.radial;
  pole(s_min);
  for (const Ring& ring : rings) {
    const LoftStation st = sectionAt(spec.stations, std::clamp(ring.s, 0.0, spec.length));
    const glm::dvec3 centre = spec.start + spec.axis * ring.s + v_axis * st.v_shift;
    for (int j = 0; j <= n; ++j) {  // column n repeats column 0 with u = 1 (the UV seam)
      const double theta = 2 * std::numbers::pi * (j % n) / n;
      const double cu = superPow(std::cos(theta), spec.section_exponent);
      const double cv = superPow(std::sin(theta), spec.section_exponent);
      shell.vertices.push_back({centre + ring.scale * (spec.u * (st.a * cu) + v_axis * (st.b * cv)),
                                glm::dvec2(static_cast<double>(j) / n, along(ring.s))});
    }
  }
  pole(s_max);

  // Columns turn right-handed about the axis, so (ring i, j) → (i, j+1) → (i+1, j+1) is
  // counter-clockwise from outside; write the reverse.
  const int stride = n + 1;
  const int first = 1;
  const int ring_count = static_cast<int>(rings.size());
  const int end_pole = static_cast<int>(shell.vertices.size()) - 1;
  auto at = [&](int ring, int j) { return first + ring * stride + j; };
  for (int j = 0; j < n; ++j) shell.triangles.push_back({0, at(0, j), at(0, j + 1)});
  for (int i = 0; i + 1 < ring_count; ++i)
    for (int j = 0; j < n; ++j) {
      shell.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      shell.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
    }
  for (int j = 0; j < n; ++j)
    shell.triangles.push_back({at(ring_count - 1, j), end_pole, at(ring_count - 1, j + 1)});
  return shell;
}

Shell sphereShell(const glm::dvec3& centre, double radius, int radial, int cap_rings) {
  LoftSpec spec;
  spec.start = centre;
  spec.stations = {{0, radius, radius, 0}};
  spec.cap_start = spec.cap_end = radius;
  spec.radial = radial;
  spec.cap_rings = cap_rings;
  return loftShell(spec);
}

LoftSpec capsuleSpec(const glm::dvec3& from, const glm::dvec3& to, double r0, double r1, int radial,
                     double ring_spacing) {
  LoftSpec spec;
  spec.start = from;
  spec.length = glm::length(to - from);
  spec.axis = (to - from) / spec.length;
  // any unit vector ⟂ axis; limbs run roughly along Z, so start from model Y
  glm::dvec3 u = glm::cross(spec.axis, glm::dvec3(0, 1, 0));
  if (glm::length(u) < 1e-6) u = glm::cross(spec.axis, glm::dvec3(0, 0, 1));
  spec.u = glm::normalize(u);
  spec.stations = {{0, r0, r0, 0}, {spec.length, r1, r1, 0}};
  spec.cap_start = r0;
  spec.cap_end = r1;
  spec.radial = radial;
  spec.ring_spacing = ring_spacing;
  return spec;
}

}  // namespace romscope::render
