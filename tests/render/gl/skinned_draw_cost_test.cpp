// What the one-skin humanoid costs to draw on this machine's GL (issue 19.1: the frame must stay
// above 60 fps at 1920x1080 on llvmpipe; the whole frame is measured by `romscope bench render`).
// Reported, never asserted: timings depend on the machine. ROMSCOPE_COMPARE_MD5=FILE.md5mesh adds
// the same measurement for another humanoid (say the previous asset, from git show), drawn in
// alternation with this one so that both see the same load.
#include <chrono>
#include <cstdlib>
#include <memory>

#include <doctest/doctest.h>

#include "gl_test_support.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/offscreen.h"
#include "render/gl/skinned_mesh_renderer.h"
#include "render/humanoid/pose.h"

namespace romscope::render {
namespace {

using test::glContext;
using test::humanoidMesh;

struct DrawBench {
  explicit DrawBench(const SkinnedMesh& m) : mesh(m), renderer(m) {
    SkeletonPose pose = bindPose(mesh);
    const JointPreset preset = jointPreset(Joint::Elbow, Side::Right);
    applyJointAngles(mesh, preset, *rawFromClinical(preset, Eigen::Vector3d(90, 0, 60)), &pose);
    palette = skinningPalette(mesh, pose);
  }
  // Mean ms of one full-screen draw of the figure (filling the height of the frame).
  double drawMs(int frames) {
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0, 0.9f, 2.6f), glm::vec3(0, 0.9f, 0), glm::vec3(0, 1, 0));
    const glm::mat4 projection =
        glm::perspective(glm::radians(40.0f), 1920.0f / 1080.0f, 0.1f, 20.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      renderer.draw(view, projection, model, palette, SkinStyle{});
    }
    glFinish();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
               .count() /
           frames;
  }
  const SkinnedMesh& mesh;
  SkinnedMeshRenderer renderer;
  std::vector<glm::mat4> palette;
};

TEST_CASE("the skinned humanoid's draw cost at 1920x1080 (reported)") {
  glContext();
  OffscreenTarget target(1920, 1080);
  target.bind();
  DrawBench current(humanoidMesh());
  std::unique_ptr<SkinnedMesh> other_mesh;
  std::unique_ptr<DrawBench> other;
  if (const char* path = std::getenv("ROMSCOPE_COMPARE_MD5")) {
    other_mesh = std::make_unique<SkinnedMesh>(loadSkinnedMesh(path));
    other = std::make_unique<DrawBench>(*other_mesh);
  }
  current.drawMs(2);  // warm-up: shader compile, first uploads
  if (other) other->drawMs(2);
  double ms = 0, other_ms = 0;
  constexpr int kRounds = 3, kFrames = 10;
  for (int round = 0; round < kRounds; ++round) {
    ms += current.drawMs(kFrames) / kRounds;
    if (other) other_ms += other->drawMs(kFrames) / kRounds;
  }
  MESSAGE("on " << glRendererString() << ": humanoid (" << current.mesh.indices.size() / 3
                << " triangles) " << ms << " ms per 1920x1080 draw");
  if (other)
    MESSAGE("compared with " << std::string(std::getenv("ROMSCOPE_COMPARE_MD5")) << " ("
                             << other_mesh->indices.size() / 3 << " triangles): " << other_ms
                             << " ms");
  CHECK(glErrors() == "");
  CHECK(ms > 0.0);
  OffscreenTarget::bindDefault();
}

}  // namespace
}  // namespace romscope::render

namespace romscope::render {
namespace {

// Close-ups for eyeballing (ROMSCOPE_RENDER_GL_ARTIFACTS=<dir>): the face from the front and
// three-quarters, the right hand pronated 90°, the right arm raised 150°.
TEST_CASE("close-ups of the face, the pronated hand and the raised arm draw without GL errors") {
  glContext();
  constexpr int kSize = 512;
  OffscreenTarget target(kSize, kSize);
  target.bind();
  const SkinnedMesh& mesh = humanoidMesh();
  SkinnedMeshRenderer renderer(mesh);
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
  auto shot = [&](const std::string& name, const SkeletonPose& pose, glm::vec3 eye,
                  glm::vec3 target_point, float fov_deg) {
    glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    const glm::mat4 view = glm::lookAt(eye, target_point, glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(glm::radians(fov_deg), 1.0f, 0.05f, 20.0f);
    renderer.draw(view, projection, model, skinningPalette(mesh, pose), SkinStyle{});
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    const std::vector<std::uint8_t> rgba = readPixelsRgba(kSize, kSize);
    int lit = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) lit += rgba[i] > 90 ? 1 : 0;
    CHECK(lit > kSize * kSize / 20);  // the body is in the picture
    const char* dir = std::getenv("ROMSCOPE_RENDER_GL_ARTIFACTS");
    if (dir != nullptr && *dir != '\0') writePng(std::string(dir) + "/" + name, kSize, kSize, rgba);
  };
  // GL world after the model matrix: Y up, the figure faces +Z, its right on −X.
  const SkeletonPose rest = bindPose(mesh);
  shot("closeup_face_front.png", rest, {0, 1.62f, 0.9f}, {0, 1.62f, 0}, 22);
  shot("closeup_face_three_quarter.png", rest, {-0.6f, 1.66f, 0.65f}, {0, 1.62f, 0}, 22);
  SkeletonPose pronated = bindPose(mesh);
  const JointPreset elbow = jointPreset(Joint::Elbow, Side::Right);
  applyJointAngles(mesh, elbow, *rawFromClinical(elbow, Eigen::Vector3d(90, 0, 90)), &pronated);
  shot("closeup_hand_pronated.png", pronated, {-0.9f, 1.15f, 0.9f}, {-0.25f, 1.05f, 0.25f}, 30);
  SkeletonPose raised = bindPose(mesh);
  raised.local_rotation[static_cast<std::size_t>(mesh.jointIndex("shoulder_R"))] =
      glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(150.0f), glm::vec3(0, 1, 0)));
  shot("closeup_arm_raised.png", raised, {-0.5f, 1.5f, 1.6f}, {-0.2f, 1.5f, 0}, 40);
  CHECK(glErrors() == "");
  OffscreenTarget::bindDefault();
}

}  // namespace
}  // namespace romscope::render
