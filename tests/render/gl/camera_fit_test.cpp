// The orbit camera's framing: fit() makes points span the asked share of the view, centred;
// the clinical views look along the planes' normals; the turntable turns at its rate.
#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include <doctest/doctest.h>

#include "render/gl/orbit_camera.h"

namespace romscope::render {
namespace {

// An upright forearm-sized set of points off the origin (GL world, metres).
std::vector<glm::vec3> armPoints() {
  return {{-0.2f, 1.45f, 0.0f}, {-0.22f, 1.15f, 0.02f}, {-0.2f, 0.9f, 0.1f}, {-0.18f, 0.8f, 0.15f}};
}

}  // namespace

TEST_CASE("fit makes the points span the asked share of the view's height, centred") {
  for (float aspect : {16.0f / 9.0f, 1.3f, 0.8f}) {
    for (float yaw : {-90.0f, -35.0f, 0.0f, 62.0f}) {
      OrbitCamera cam;
      cam.yaw_deg = yaw;
      cam.fit(armPoints(), aspect, 0.8f);
      const ScreenSpan s = screenSpan(cam, armPoints(), aspect);
      CAPTURE(aspect);
      CAPTURE(yaw);
      CHECK(std::max(s.height, s.width) == doctest::Approx(0.8f).epsilon(0.01));
      CHECK(s.height <= 0.801f);
      CHECK(std::abs(s.centre.x) < 0.02f);
      CHECK(std::abs(s.centre.y) < 0.02f);
      CHECK(cam.yaw_deg == yaw);  // the direction is kept
    }
  }
}

TEST_CASE("fit on points wider than the view fills its width instead") {
  const std::vector<glm::vec3> wide = {{-1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {0.0f, 1.1f, 0.0f}};
  OrbitCamera cam;
  cam.yaw_deg = 0.0f;
  cam.pitch_deg = 0.0f;
  cam.fit(wide, 1.0f, 0.9f);
  const ScreenSpan s = screenSpan(cam, wide, 1.0f);
  CHECK(s.width == doctest::Approx(0.9f).epsilon(0.01));
  CHECK(s.height < 0.2f);
}

TEST_CASE("the clinical views look along their planes' normals") {
  OrbitCamera cam;
  cam.target = glm::vec3(0.0f, 1.0f, 0.0f);
  cam.lookFrom(ClinicalView::Sagittal, false);  // the subject's right is −X in GL world
  glm::vec3 d = glm::normalize(cam.eye() - cam.target);
  CHECK(d.x == doctest::Approx(-1.0f).epsilon(1e-4));
  cam.lookFrom(ClinicalView::Sagittal, true);
  d = glm::normalize(cam.eye() - cam.target);
  CHECK(d.x == doctest::Approx(1.0f).epsilon(1e-4));
  cam.lookFrom(ClinicalView::Frontal, false);  // the character faces +Z
  d = glm::normalize(cam.eye() - cam.target);
  CHECK(d.z == doctest::Approx(1.0f).epsilon(1e-4));
  cam.lookFrom(ClinicalView::Transverse, false);
  d = glm::normalize(cam.eye() - cam.target);
  CHECK(d.y > 0.99f);  // from above
}

TEST_CASE("the turntable turns kTurntableDegPerS a second and wraps") {
  OrbitCamera cam;
  cam.yaw_deg = 170.0f;
  cam.turn(1.0f);
  CHECK(cam.yaw_deg == doctest::Approx(std::remainder(170.0f + kTurntableDegPerS, 360.0f)));
  CHECK(cam.yaw_deg < 0.0f);  // 182° wrapped to −178°
}

}  // namespace romscope::render
