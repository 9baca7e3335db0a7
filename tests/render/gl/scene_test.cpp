// HumanoidScene: draws every layer without GL errors, clears only its viewport and hands GL back
// in the state Dear ImGui's OpenGL3 backend expects. Line helpers and the orbit camera.
#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "gl_test_support.h"
#include "render/gl/frames.h"
#include "render/gl/gl_error.h"
#include "render/gl/humanoid_scene.h"
#include "render/gl/offscreen.h"

namespace romscope::render {
namespace {

using test::glContext;

// A 1.75 m "figure": a box from the floor to 1.75 m, skinned to one joint, in MD5 space.
SkinnedMesh boxFigure() {
  SkinnedMesh mesh;
  SkeletonJoint root;
  root.name = "root";
  mesh.joints.push_back(root);
  mesh.parts = {"body"};
  const glm::vec3 lo(-0.2f, -0.15f, 0.0f);
  const glm::vec3 hi(0.2f, 0.15f, 1.75f);
  for (int i = 0; i < 8; ++i) {
    SkinnedVertex v;
    v.position = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    v.normal = glm::normalize(v.position - glm::vec3(0, 0, 0.875f));
    v.weights = {1, 0, 0, 0};
    mesh.vertices.push_back(v);
  }
  // CCW from outside: the faces of the cube (x-, x+, y-, y+, z-, z+).
  const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    for (std::uint32_t k : {f[0], f[1], f[2], f[0], f[2], f[3]}) mesh.indices.push_back(k);
  }
  return mesh;
}

// The box from straight in front on a black 200x200 target, every layer off: the ghost, stencil
// and landmark tests start here and turn on what each checks. The posed palette moves the box 1 m
// to the character's left (+X), out of the way of the neutral ghost at the centre.
struct FrontView {
  HiddenGlContext& context = glContext();  // current before the scene makes its GL objects
  SkinnedMesh mesh = boxFigure();
  HumanoidScene scene{mesh};
  OffscreenTarget target{200, 200};
  const std::vector<glm::mat4> posed{glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0, 0))};
  const std::vector<glm::mat4> neutral{glm::mat4(1.0f)};
  SceneInput in;

  FrontView() {
    target.bind();
    scene.camera().yaw_deg = 0.0f;  // straight at the front
    scene.camera().pitch_deg = 0.0f;
    in.show = SceneShow{false, false, false, false, false};
    in.background = {0, 0, 0, 1};
  }
  ~FrontView() { OffscreenTarget::bindDefault(); }
  FrontView(const FrontView&) = delete;
  FrontView& operator=(const FrontView&) = delete;

  void draw() { scene.draw(in, 0, 0, 200, 200); }
};

int pixelsDifferentFrom(const std::vector<std::uint8_t>& rgba, int w, int x0, int y0, int x1,
                        int y1, glm::u8vec3 colour) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = rgba.data() + (y * w + x) * 4;
      if (std::abs(p[0] - colour.r) + std::abs(p[1] - colour.g) + std::abs(p[2] - colour.b) > 6) {
        ++count;
      }
    }
  }
  return count;
}

TEST_CASE("the scene draws every layer into its viewport only and restores ImGui's state") {
  glContext();
  const SkinnedMesh mesh = boxFigure();
  HumanoidScene scene(mesh);
  constexpr int kW = 320;
  constexpr int kH = 240;
  OffscreenTarget target(kW, kH);
  target.bind();
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);  // magenta outside the scene's viewport
  glClear(GL_COLOR_BUFFER_BIT);

  const std::vector<glm::mat4> palette{glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 0, 1))};
  const std::vector<glm::mat4> neutral{glm::mat4(1.0f)};
  SceneInput in;
  in.palette = palette;
  in.neutral_palette = neutral;
  in.highlighted_part = 0;
  in.gizmo = isbGizmoFrame(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 1.4f)));
  in.arc =
      RomArc{glm::vec3(0, 0, 1.4f), glm::vec3(-1, 0, 0), glm::vec3(0, 0, -1), 0.0f, 120.0f, 0.3f};
  in.show = SceneShow{true, true, true, true, true};
  in.background = {0.1f, 0.2f, 0.3f, 1.0f};
  // GL viewport: right 240 columns, bottom 200 rows → image columns 80.., rows 40..
  scene.draw(in, 80, 0, 240, 200);
  CHECK(glErrors() == "");

  CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
  CHECK(glIsEnabled(GL_CULL_FACE) == GL_FALSE);
  CHECK(glIsEnabled(GL_SCISSOR_TEST) == GL_FALSE);
  GLint viewport[4]{};
  glGetIntegerv(GL_VIEWPORT, viewport);
  CHECK(viewport[2] == kW);  // the target's viewport, as it was before the draw
  CHECK(viewport[3] == kH);
  GLboolean depth_writes = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_writes);
  CHECK(depth_writes == GL_TRUE);

  const std::vector<std::uint8_t> rgba = readPixelsRgba(kW, kH);
  const glm::u8vec3 magenta(255, 0, 255);
  CHECK(pixelsDifferentFrom(rgba, kW, 0, 0, 80, kH, magenta) == 0);   // left strip untouched
  CHECK(pixelsDifferentFrom(rgba, kW, 80, 0, kW, 40, magenta) == 0);  // top strip untouched
  // Inside: the background plus a figure, grid, gizmo and arc covering a good share of it.
  const glm::u8vec3 background(26, 51, 77);
  const int drawn = pixelsDifferentFrom(rgba, kW, 80, 40, kW, kH, background);
  CHECK(drawn > 240 * 200 / 20);
  CHECK(drawn < 240 * 200);
  OffscreenTarget::bindDefault();
}

TEST_CASE("the ghost is translucent: it blends with the background where the pose left it") {
  FrontView view;
  view.in.palette = view.posed;
  view.scene.style().part_colours.fill(glm::vec3(1.0f));
  view.scene.style().light_direction_view = {0, 0, 1};
  view.draw();
  const std::vector<std::uint8_t> without = readPixelsRgba(200, 200);
  view.in.neutral_palette = view.neutral;
  view.in.show.ghost = true;
  view.in.ghost_alpha = 0.25f;
  view.draw();
  const std::vector<std::uint8_t> with = readPixelsRgba(200, 200);
  CHECK(glErrors() == "");
  // The centre column (the ghost's place) goes from black to a dim grey, never to full white.
  const std::uint8_t* before = without.data() + (100 * 200 + 100) * 4;
  const std::uint8_t* after = with.data() + (100 * 200 + 100) * 4;
  CHECK(before[0] < 5);
  CHECK(after[0] > 20);
  CHECK(after[0] < 100);
}

// For FXAA's marked mode: the scene's stencil holds kDrawnStencil where it drew (the body, the
// ghost, the lines) and the clear's 0 on the background; nothing when it is not asked to.
TEST_CASE("the scene marks in the stencil what it drew, when asked, and leaves alpha at 1") {
  FrontView view;
  view.in.palette = view.posed;
  view.in.neutral_palette = view.neutral;  // the ghost at the centre, the posed box to its side
  view.in.show.ghost = true;
  const auto stencil = [] {
    std::vector<std::uint8_t> s(200 * 200);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 200, 200, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
    return s;
  };
  const auto marked = [](const std::vector<std::uint8_t>& s) {
    int n = 0;
    for (std::uint8_t v : s) n += v == kDrawnStencil ? 1 : 0;
    return n;
  };
  view.draw();
  CHECK(marked(stencil()) == 0);
  view.in.mark_drawn = true;
  view.draw();
  const std::vector<std::uint8_t> s = stencil();
  const std::vector<std::uint8_t> rgba = readPixelsRgba(200, 200);
  CHECK(glErrors() == "");
  CHECK(s[100 * 200 + 100] == kDrawnStencil);  // the ghost (GL rows: the centre either way)
  CHECK(s[0] == 0);                            // a corner: background
  long drawn = 0, marked_drawn = 0, translucent = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(199 - y) * 200 + x) * 4;
      const bool is_drawn = p[0] > 5 || p[1] > 5 || p[2] > 5;
      drawn += is_drawn ? 1 : 0;
      marked_drawn += is_drawn && s[static_cast<std::size_t>(y) * 200 + x] == kDrawnStencil;
      translucent += p[3] != 255 ? 1 : 0;
    }
  CHECK(drawn > 1000);
  CHECK(marked_drawn == drawn);  // every drawn pixel marked
  CHECK(translucent == 0);  // the ghost's blending keeps the target opaque (a screenshot's alpha)
  CHECK(marked(s) < 200 * 200 / 2);
}

TEST_CASE("the landmark to digitise is drawn in yellow over the body, even inside it") {
  FrontView view;
  view.in.palette = view.neutral;  // the box at the centre, unmoved
  view.scene.style().part_colours.fill(glm::vec3(0.3f));
  const auto yellow = [](const std::vector<std::uint8_t>& rgba) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
      n += rgba[i] > 200 && rgba[i + 1] > 180 && rgba[i + 2] < 80 ? 1 : 0;
    return n;
  };
  view.draw();
  CHECK(yellow(readPixelsRgba(200, 200)) == 0);
  view.in.landmark = glm::vec3(0.0f, 0.0f, 1.0f);  // the box's centre: hidden by its front face
  view.draw();
  CHECK(glErrors() == "");
  CHECK(yellow(readPixelsRgba(200, 200)) > 20);
  LineBatch batch;
  addLandmarkMarker(batch, glm::vec3(1, 2, 3), 0.5f, glm::vec4(1));
  CHECK(batch.lines.size() == 2 * (3 * 24 + 3));  // three rings of 24 segments and a cross
  for (const ColouredVertex& p : batch.lines)
    CHECK(glm::length(p.position - glm::vec3(1, 2, 3)) <= 0.81f);
}

TEST_CASE("line helpers: arc rim, grid and axes") {
  RomArc arc;
  arc.centre = {0, 0, 1};
  arc.axis = {0, 0, 2};                // normalised inside
  arc.start_direction = {1, 0, 0.5f};  // made orthogonal to the axis
  arc.min_deg = -30.0f;
  arc.max_deg = 90.0f;
  arc.radius = 0.5f;
  const std::vector<glm::vec3> rim = arcRim(arc, 12);
  REQUIRE(rim.size() == 13);
  CHECK(rim.front().x == doctest::Approx(0.5 * std::cos(glm::radians(30.0))));
  CHECK(rim.front().y == doctest::Approx(-0.25));
  CHECK(rim.back().x == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(rim.back().y == doctest::Approx(0.5));  // +90° about +Z takes +X to +Y
  for (const glm::vec3& p : rim) CHECK(p.z == doctest::Approx(1.0));
  LineBatch batch;
  addRomArc(batch, arc, 12);
  CHECK(batch.triangles.size() == 12 * 3);
  CHECK(batch.lines.size() == (12 + 2) * 2);
  arc.axis = {0, 0, 0};
  CHECK(arcRim(arc, 12).empty());

  batch.clear();
  addFloorGrid(batch, 1.0f, 0.25f, glm::vec4(1));
  CHECK(batch.lines.size() == 9 * 2 * 2);
  for (const ColouredVertex& v : batch.lines) CHECK(v.position.z == 0.0f);

  batch.clear();
  addAxes(batch, isbGizmoFrame(glm::mat4(1.0f)), 0.1f);
  REQUIRE(batch.lines.size() == 6);
  CHECK(batch.lines[1].position.y == doctest::Approx(-0.1));  // ISB X: anterior = MD5 −Y
  CHECK(batch.lines[3].position.z == doctest::Approx(0.1));   // ISB Y: superior = MD5 +Z
  CHECK(batch.lines[5].position.x == doctest::Approx(-0.1));  // ISB Z: right = MD5 −X
  CHECK(batch.lines[1].colour.r > batch.lines[1].colour.g);   // X red

  batch.clear();
  const std::vector<glm::vec3> joints{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}};
  const std::vector<int> parents{-1, 0, 1};
  addBones(batch, joints, parents, glm::vec4(1));
  CHECK(batch.lines.size() == 4);
}

TEST_CASE("orbit camera: default frames a standing figure, orbit and zoom stay sane") {
  OrbitCamera camera;
  const glm::mat4 view_projection = camera.projection(16.0f / 9.0f) * camera.view();
  for (const glm::vec3 point : {glm::vec3(0, 0, 0), glm::vec3(0, 1.75f, 0),
                                glm::vec3(0.8f, 1.4f, 0), glm::vec3(-0.8f, 1.4f, 0)}) {
    const glm::vec4 clip = view_projection * glm::vec4(point, 1.0f);
    CHECK(std::abs(clip.x / clip.w) < 0.9f);
    CHECK(std::abs(clip.y / clip.w) < 0.95f);
  }
  // Three-quarter front from the character's right: camera in front (+Z) and on −X.
  CHECK(camera.eye().z > 1.0f);
  CHECK(camera.eye().x < -1.0f);
  const float distance = camera.distance;
  camera.zoom(2.0f);
  CHECK(camera.distance < distance);
  camera.zoom(-1000.0f);
  CHECK(camera.distance <= 20.0f);
  camera.orbit(0.0f, 10000.0f);
  CHECK(camera.pitch_deg <= 85.0f);
  const glm::mat4 view = camera.view();
  CHECK(std::isfinite(view[0][0]));
  const float yaw = camera.yaw_deg;
  camera.orbit(100.0f, 0.0f);
  CHECK(camera.yaw_deg != doctest::Approx(yaw));
}

}  // namespace
}  // namespace romscope::render

namespace romscope::render {
namespace {

// ndc of a world point under a projection and the scene camera's view
glm::vec2 ndcOf(const glm::mat4& projection, const OrbitCamera& camera, const glm::vec3& p) {
  const glm::vec4 c = projection * camera.view() * glm::vec4(p, 1.0f);
  return glm::vec2(c) / c.w;
}

TEST_CASE("hidden top rows: the picture of the rows below, extended upwards over them") {
  glContext();
  HumanoidScene scene(boxFigure());
  const OrbitCamera& cam = scene.camera();
  constexpr int kW = 800, kH = 600, kHidden = 150;
  // no hidden rows: the camera's own projection of the viewport's aspect
  const glm::mat4 plain = scene.projection(kW, kH, 0);
  const glm::mat4 own = cam.projection(static_cast<float>(kW) / kH);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(plain[c][r] == doctest::Approx(own[c][r]));
  // hidden rows: what the camera shows in an 800x450 view lands in the viewport's lower 450 rows
  const glm::mat4 shown = cam.projection(static_cast<float>(kW) / (kH - kHidden));
  const glm::mat4 full = scene.projection(kW, kH, kHidden);
  for (const glm::vec3 p : {cam.target, cam.target + glm::vec3(0.2f, 0.3f, 0.0f),
                            cam.target + glm::vec3(-0.1f, -0.4f, 0.1f)}) {
    const glm::vec2 a = ndcOf(shown, cam, p), b = ndcOf(full, cam, p);
    CHECK(b.x == doctest::Approx(a.x));
    // rows from the bottom: (a.y + 1) / 2 of the shown 450 rows is (b.y + 1) / 2 of all 600
    CHECK((b.y + 1.0f) * 0.5f * kH == doctest::Approx((a.y + 1.0f) * 0.5f * (kH - kHidden)));
  }
  CHECK(glErrors() == "");
}

}  // namespace
}  // namespace romscope::render
