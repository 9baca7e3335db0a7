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
