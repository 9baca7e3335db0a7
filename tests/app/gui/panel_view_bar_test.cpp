// The view bar's close-up (`romscope --view closeup`): the camera follows the moving segment and
// what it carries (the elbow: the forearm and the hand) close, for README pictures and teaching.
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/humanoid_view.h"
#include "offscreen_options.h"

using namespace romscope;
using namespace romscope::app;

namespace {

AppOptions laptop() {
  return test::offscreenScripted(1366, 768);
}

// The forearm and the hand where the exam has them now: the segment joints below the upper arm.
std::vector<glm::vec3> forearmAndHand(const HumanoidView& h) {
  std::vector<glm::vec3> points = h.segmentPoints();
  REQUIRE(points.size() >= 3);
  points.erase(points.begin());  // the shoulder
  return points;
}

}  // namespace

TEST_CASE("--view names the view bar's cameras") {
  CHECK(parseCameraView("closeup") == CameraView::CloseUp);
  CHECK(parseCameraView("joint") == CameraView::Joint);
  CHECK(parseCameraView("whole") == CameraView::WholeBody);
  CHECK(parseCameraView("sagittal") == CameraView::Sagittal);
  CHECK(parseCameraView("frontal") == CameraView::Frontal);
  CHECK(parseCameraView("transverse") == CameraView::Transverse);
  CHECK_FALSE(parseCameraView("close-up").has_value());
}

TEST_CASE("the close-up follows the forearm and the hand, closer than the joint's view") {
  App app(laptop());
  for (int i = 0; i < 120; ++i) app.frame();
  const float joint_distance = app.humanoid().camera().distance;
  app.panels().view_request = CameraView::CloseUp;
  // through the exam (flexion, then pronation): every look finds them filling the view
  for (int look = 0; look < 12; ++look) {
    for (int i = 0; i < 100; ++i) app.frame();
    HumanoidView& h = app.humanoid();
    REQUIRE(h.close_up);
    const render::ScreenSpan s = render::screenSpan(h.camera(), forearmAndHand(h), h.lastAspect());
    CAPTURE(look);
    CHECK(std::max(s.width, s.height) >= 0.65f);    // close
    CHECK(std::abs(s.centre.x) + s.width <= 1.0f);  // and whole
    CHECK(std::abs(s.centre.y) + s.height <= 1.0f);
    CHECK(h.camera().distance < 0.7f * joint_distance);
  }
  // the joint's view again
  app.panels().view_request = CameraView::Joint;
  for (int i = 0; i < 3; ++i) app.frame();
  CHECK_FALSE(app.humanoid().close_up);
}

// The wrist's subtree is the hand alone: framed by itself it filled the view and no forearm
// showed, so no angle did. The close-up takes the forearm's distal part with it.
TEST_CASE("the wrist's close-up shows the forearm's end with the hand") {
  AppOptions o = laptop();
  o.joint = Joint::Wrist;
  App app(o);
  for (int i = 0; i < 120; ++i) app.frame();
  const float joint_distance = app.humanoid().camera().distance;
  app.panels().view_request = CameraView::CloseUp;
  for (int look = 0; look < 6; ++look) {
    for (int i = 0; i < 100; ++i) app.frame();
    HumanoidView& h = app.humanoid();
    REQUIRE(h.close_up);
    // forearm_twist (mid-forearm), the wrist and the hand's end, where the exam has them
    const std::vector<glm::vec3> points = h.segmentPoints();
    REQUIRE(points.size() == 3);
    const render::ScreenSpan s = render::screenSpan(h.camera(), points, h.lastAspect());
    CAPTURE(look);
    CHECK(std::abs(s.centre.x) + s.width <= 1.0f);
    CHECK(std::abs(s.centre.y) + s.height <= 1.0f);
    CHECK(std::max(s.width, s.height) >= 0.5f);  // still a close-up
    CHECK(h.camera().distance < joint_distance);
  }
}
