// The 3D view frames the examined joint: its two segments (over their normal range) span 60–95 %
// of the view's height at 1366×768, for every joint, and stay in view while the exam moves
// them; the clinical views frame the joint again.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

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

void checkFramed(App& app) {
  HumanoidView& h = app.humanoid();
  const float aspect = h.lastAspect();
  REQUIRE(aspect > 0.0f);
  const render::ScreenSpan framed = render::screenSpan(h.camera(), h.framingPoints(), aspect);
  CHECK(framed.height >= 0.6f);
  CHECK(framed.height <= 0.95f);
  CHECK(framed.width <= 0.95f);
  // the segments where the exam has them now: inside the view
  const render::ScreenSpan now = render::screenSpan(h.camera(), h.segmentPoints(), aspect);
  CHECK(std::abs(now.centre.x) + now.width <= 1.0f);
  CHECK(std::abs(now.centre.y) + now.height <= 1.0f);
}

}  // namespace

TEST_CASE("the camera fits the examined joint's segments at 1366x768") {
  App app(laptop());
  for (int i = 0; i < 120; ++i) app.frame();
  CHECK(app.humanoid().framingPoints().size() >= 9);  // 3+ joints × 3 poses
  checkFramed(app);
  for (Joint j : allJoints()) {
    CAPTURE(static_cast<int>(j));
    ExamSettings s = app.session().settings();
    s.joint = j;
    app.session().apply(s);
    for (int i = 0; i < 3; ++i) app.frame();
    checkFramed(app);
  }
}

// The shoulder's primary angle is the elevation (the plane of elevation has no range of its own):
// the camera frames the arm over it, so the raised arm stays in view while the exam moves it
// (framed over the plane of elevation's scale, the raised arm left the view at the right).
TEST_CASE("the raised arm stays in view through the shoulder's exam") {
  AppOptions o = laptop();
  o.joint = Joint::Shoulder;
  App app(o);
  for (int frame = 0; frame < 900; ++frame) {
    app.frame();
    if (frame % 30 != 29) continue;
    CAPTURE(frame);
    checkFramed(app);
  }
}

TEST_CASE("the clinical views and the turntable keep the joint framed") {
  App app(laptop());
  for (int i = 0; i < 60; ++i) app.frame();
  for (auto v : {render::ClinicalView::Sagittal, render::ClinicalView::Frontal,
                 render::ClinicalView::Transverse}) {
    app.humanoid().lookFrom(v);
    app.frame();
    checkFramed(app);
  }
  app.humanoid().lookFrom(render::ClinicalView::Sagittal);
  app.frame();
  CHECK(app.humanoid().camera().yaw_deg == doctest::Approx(-90.0f));  // the right elbow's side
  app.humanoid().turntable = true;
  const float before = app.humanoid().camera().yaw_deg;
  for (int i = 0; i < 60; ++i) app.frame();  // one virtual second
  CHECK(std::remainder(app.humanoid().camera().yaw_deg - before, 360.0f) ==
        doctest::Approx(render::kTurntableDegPerS).epsilon(0.02));
}
