// The teaching gimbal's geometry: the rings nest in the sequence's order (outer = first
// rotation), the inner ring ends at the whole rotation for each of the 12 sequences, and gimbal
// lock is flagged as the middle angle reaches its singular value.
#include <array>
#include <cmath>
#include <glm/glm.hpp>

#include <doctest/doctest.h>

#include "app/gui/gimbal.h"
#include "core/geometry/euler.h"

using namespace romscope;
using namespace romscope::app;

namespace {

glm::dmat3 fromEigen(const Eigen::Matrix3d& m) {
  glm::dmat3 g;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) g[c][r] = m(r, c);
  return g;
}

double maxDifference(const glm::dmat3& a, const glm::dmat3& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

glm::dvec3 unit(int k) {
  glm::dvec3 e(0.0);
  e[k] = 1.0;
  return e;
}

}  // namespace

TEST_CASE("each ring turns in the sequence's order and the inner ring is the whole rotation") {
  const glm::dvec3 angles(35.0, -50.0, 70.0);
  for (const EulerSequence& seq : allEulerSequences()) {
    CAPTURE(seq.name());
    const GimbalRings g = gimbalRings(seq.axes, angles);
    const Eigen::Vector3d rad = Eigen::Vector3d(angles.x, angles.y, angles.z) * M_PI / 180.0;
    // ring k's frame is the first k + 1 rotations (core's composition, independent of the gimbal)
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3d partial = Eigen::Matrix3d::Identity();
      for (int i = 0; i <= k; ++i)
        partial = partial * axisRotation(seq.axes[static_cast<std::size_t>(i)], rad[i]);
      CHECK(maxDifference(glm::dmat3(g.rings[static_cast<std::size_t>(k)].frame),
                          fromEigen(partial)) < 1e-5);
    }
    CHECK(maxDifference(glm::dmat3(g.rings[2].frame), fromEigen(composeEuler(seq, rad))) < 1e-5);
    // the outer ring turns about the fixed frame's first axis, the middle one about the outer
    // ring's second, the inner one about the middle ring's third
    CHECK(glm::length(glm::dvec3(g.rings[0].axis) - unit(seq.axes[0])) < 1e-6);
    CHECK(glm::length(glm::dvec3(g.rings[1].axis) -
                      glm::dmat3(g.rings[0].frame) * unit(seq.axes[1])) < 1e-6);
    CHECK(glm::length(glm::dvec3(g.rings[2].axis) -
                      glm::dmat3(g.rings[1].frame) * unit(seq.axes[2])) < 1e-6);
    for (const GimbalRing& r : g.rings)
      CHECK(std::abs(glm::dot(r.axis, r.spoke)) < 1e-5f);  // the knob lies in the ring's plane
  }
}

TEST_CASE("gimbal lock is flagged as the middle angle reaches ±90° (Cardan) or 0° (Euler)") {
  for (const EulerSequence& seq : allEulerSequences()) {
    CAPTURE(seq.name());
    const double singular = seq.proper() ? 0.0 : 90.0;
    for (double sign : {1.0, -1.0}) {
      const double at = seq.proper() ? singular : sign * singular;
      const GimbalRings locked = gimbalRings(seq.axes, {20.0, at, -30.0});
      CHECK(locked.locked);
      CHECK(locked.near_lock);
      CHECK(locked.margin_deg < 0.1);
      // the inner ring's axis lies along the outer ring's: the two rings in one plane
      CHECK(std::abs(glm::dot(locked.rings[0].axis, locked.rings[2].axis)) > 0.9999f);
    }
    const double near = seq.proper() ? 10.0 : 80.0;
    const GimbalRings close = gimbalRings(seq.axes, {20.0, near, -30.0});
    CHECK(close.near_lock);
    CHECK_FALSE(close.locked);
    CHECK(close.margin_deg == doctest::Approx(10.0).epsilon(1e-4));
    const GimbalRings free = gimbalRings(seq.axes, {20.0, seq.proper() ? 60.0 : 30.0, -30.0});
    CHECK_FALSE(free.near_lock);
    CHECK(free.margin_deg == doctest::Approx(60.0).epsilon(1e-4));
  }
}
