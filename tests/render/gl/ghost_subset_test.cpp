// The neutral ghost drawn only where the examined joint moves the skin (SceneInput::
// ghost_moving_joint): the same picture as the whole ghost, from a fraction of the triangles.
#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "gl_test_support.h"
#include "render/gl/gl_error.h"
#include "render/gl/humanoid_scene.h"
#include "render/gl/offscreen.h"
#include "render/humanoid/pose.h"

namespace romscope::render {
namespace {

using test::glContext;
using test::humanoidMesh;

constexpr int kSize = 320;

std::vector<std::uint8_t> drawGhost(HumanoidScene& scene, const SceneInput& in) {
  OffscreenTarget target(kSize, kSize, 1);
  target.bind();
  scene.draw(in, 0, 0, kSize, kSize);
  target.resolve();
  std::vector<std::uint8_t> rgba = readPixelsRgba(kSize, kSize);
  OffscreenTarget::bindDefault();
  return rgba;
}

TEST_CASE("the ghost's moving part alone draws the same picture as the whole ghost") {
  glContext();
  const SkinnedMesh& mesh = humanoidMesh();
  const int elbow = drivenJoint(mesh, Joint::Elbow, Side::Right);
  REQUIRE(elbow >= 0);
  SkeletonPose pose = bindPose(mesh);
  pose.local_rotation[static_cast<std::size_t>(elbow)] =
      glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(80.0f), glm::vec3(1, 0, 0)));
  const std::vector<glm::mat4> posed = skinningPalette(mesh, pose);
  const std::vector<glm::mat4> neutral = skinningPalette(mesh, bindPose(mesh));
  HumanoidScene scene(mesh);
  SceneInput in;
  in.palette = posed;
  in.neutral_palette = neutral;
  in.show.grid = false;
  const std::vector<std::uint8_t> whole = drawGhost(scene, in);
  in.ghost_moving_joint = elbow;
  const std::vector<std::uint8_t> part = drawGhost(scene, in);
  const std::size_t drawn = scene.meshRenderer().subsetTriangleCount();
  CHECK(drawn > 0);
  CHECK(drawn * 5 < mesh.indices.size() / 3);  // the forearm and hand: a small share
  long differ = 0, figure = 0;
  for (std::size_t i = 0; i < whole.size(); i += 4) {
    const bool background = whole[i] == part[i] && whole[i] < 60 && whole[i + 2] < 60;
    if (!background) ++figure;
    if (std::abs(whole[i] - part[i]) > 8 || std::abs(whole[i + 2] - part[i + 2]) > 8) ++differ;
  }
  CHECK(figure > 2000);
  CHECK(differ * 200 < figure);  // where the hidden ghost met the body's depth: a few pixels
  // a joint whose subtree is the whole body: every triangle
  in.ghost_moving_joint = 0;
  drawGhost(scene, in);
  CHECK(scene.meshRenderer().subsetTriangleCount() == mesh.indices.size() / 3);
  CHECK(glErrors() == "");
}

}  // namespace
}  // namespace romscope::render
