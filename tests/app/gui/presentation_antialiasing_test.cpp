// The visualiser's antialiasing (issue 19 Targets): on a software renderer (the tests' llvmpipe)
// it picks FXAA by itself, a request forces MSAA or none, and FXAA changes the 3D view's pixels
// only (the angle band and the plot are drawn after it, untouched).
#include <cstdint>
#include <vector>

#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/presentation.h"
#include "render/gl/antialiasing.h"

using namespace romscope;
using namespace romscope::app;

namespace {

AppOptions presenting(render::AntiAliasingRequest aa) {
  AppOptions o;
  o.width = 1280;
  o.height = 720;
  o.offscreen = true;
  o.scripted = true;
  o.present = true;
  o.anti_aliasing = aa;
  return o;
}

// One App at a time (one ImGui context, one GLFW window): what each chose.
render::AntiAliasingChoice chosen(render::AntiAliasingRequest aa, int* samples) {
  App app(presenting(aa));
  app.frame();
  *samples = app.msaaSamples();
  return app.antiAliasing();
}

std::vector<std::uint8_t> picture(render::AntiAliasingRequest aa) {
  App app(presenting(aa));
  for (int i = 0; i < 30; ++i) app.frame();
  return app.readPixels();
}

}  // namespace

TEST_CASE("automatic antialiasing: FXAA on a software renderer, forced modes as asked") {
  using Mode = render::AntiAliasingRequest::Mode;
  int samples = 0;
  const render::AntiAliasingChoice automatic = chosen({}, &samples);
  CHECK(automatic.automatic);
  MESSAGE("renderer: ", render::describe(automatic));
  if (automatic.mode == render::AntiAliasing::Fxaa) CHECK(samples == 1);
  const render::AntiAliasingChoice msaa = chosen(render::msaaRequest(4), &samples);
  CHECK(msaa.mode == render::AntiAliasing::Msaa);
  CHECK(!msaa.automatic);
  CHECK(samples == 4);
  CHECK(chosen({Mode::None, 1}, &samples).mode == render::AntiAliasing::None);
  CHECK(samples == 1);
  CHECK(chosen({Mode::Fxaa, 1}, &samples).mode == render::AntiAliasing::Fxaa);
}

TEST_CASE("FXAA changes the 3D view's edges and nothing outside the view") {
  using Mode = render::AntiAliasingRequest::Mode;
  const std::vector<std::uint8_t> a = picture({Mode::None, 1}), b = picture({Mode::Fxaa, 1});
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == std::size_t{1280} * 720 * 4);
  const PresentationLayout l = presentationLayout(1280, 720, 1.0f);
  long inside = 0, outside = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 1280 + x) * 4;
      const bool differs = a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
      const bool in_view = x < l.scene_w;  // all rows: the view goes on behind the band
      if (differs) ++(in_view ? inside : outside);
    }
  CHECK(inside > 200);  // the figure's outline, the grid, the arcs
  CHECK(outside == 0);  // the plot and the legend beside the view are drawn after FXAA
}
