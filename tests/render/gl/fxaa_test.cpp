// FXAA (render/gl/fxaa_pass.h): a diagonal edge drawn into a single-sample target and
// antialiased in place comes out with intermediate values; flat areas and the part of the
// target outside the rectangle are left as they were.
#include <doctest/doctest.h>

#include "core/error/error.h"
#include "gl_test_support.h"
#include "render/gl/fxaa_pass.h"
#include "render/gl/gl_error.h"
#include "render/gl/line_renderer.h"
#include "render/gl/offscreen.h"

namespace romscope::render {
namespace {

using test::glContext;

constexpr int kSize = 32;

// A white triangle on black whose hypotenuse crosses the view diagonally, antialiased in the
// rectangle when fxaa is true; the target's pixels read back.
std::vector<std::uint8_t> drawEdge(bool fxaa, int x, int y, int w, int h) {
  OffscreenTarget target(kSize, kSize, 1);
  FxaaPass pass(kSize, kSize);
  target.bind();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  LineBatch batch;
  batch.triangle({-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {-1.0f, 0.8f, 0.0f}, glm::vec4(1.0f));
  LineRenderer renderer;
  renderer.draw(batch, glm::mat4(1.0f));
  if (fxaa) pass.apply(target.framebuffer(), x, y, w, h);
  glDisable(GL_SCISSOR_TEST);
  target.resolve();
  std::vector<std::uint8_t> rgba = readPixelsRgba(kSize, kSize);
  OffscreenTarget::bindDefault();
  return rgba;
}

int greyPixels(const std::vector<std::uint8_t>& rgba) {
  int grey = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) grey += rgba[i] > 20 && rgba[i] < 235 ? 1 : 0;
  return grey;
}

const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, int x, int top_y) {
  return rgba.data() + (static_cast<std::size_t>(top_y) * kSize + static_cast<std::size_t>(x)) * 4;
}

TEST_CASE("FXAA gives a diagonal edge intermediate values and keeps the flat areas") {
  glContext();
  CHECK(greyPixels(drawEdge(false, 0, 0, kSize, kSize)) == 0);  // aliased without the pass
  const std::vector<std::uint8_t> rgba = drawEdge(true, 0, 0, kSize, kSize);
  CHECK(greyPixels(rgba) >= 20);  // about one grey pixel per row the edge crosses
  // far from the edge: the triangle stays white, the background black
  CHECK(pixel(rgba, 1, kSize - 2)[0] == 255);
  CHECK(pixel(rgba, kSize - 2, 1)[0] == 0);
  CHECK(pixel(rgba, kSize - 2, 1)[2] == 0);
  CHECK(glErrors() == "");
}

TEST_CASE("FXAA changes only its rectangle of the target") {
  glContext();
  // the left half (GL x 0..15) antialiased; the right half's edge stays aliased
  const std::vector<std::uint8_t> rgba = drawEdge(true, 0, 0, kSize / 2, kSize);
  int grey_left = 0, grey_right = 0;
  for (int top_y = 0; top_y < kSize; ++top_y)
    for (int x = 0; x < kSize; ++x) {
      const std::uint8_t r = pixel(rgba, x, top_y)[0];
      if (r > 20 && r < 235) ++(x < kSize / 2 ? grey_left : grey_right);
    }
  CHECK(grey_left >= 8);
  CHECK(grey_right == 0);
  CHECK(pixel(rgba, 0, kSize - 1)[0] == 255);  // inside: the triangle's corner
  CHECK(glErrors() == "");
}

TEST_CASE("an FXAA pass of no size is an input error naming the size") {
  glContext();
  CHECK_THROWS_AS(FxaaPass(0, 4), romscope::Error);
  try {
    FxaaPass pass(4, -1);
  } catch (const romscope::Error& e) {
    CHECK(e.kind() == ErrorKind::Input);
    CHECK(std::string(e.what()).find("4x-1") != std::string::npos);
  }
}

}  // namespace
}  // namespace romscope::render
