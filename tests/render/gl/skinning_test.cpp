// GPU skinning (the drawn vertex shader, captured by transform feedback) against a CPU reference.
#include <algorithm>
#include <random>
#include <stdexcept>

#include <doctest/doctest.h>

#include "core/error/error.h"
#include "gl_test_support.h"
#include "render/gl/gl_error.h"
#include "render/gl/skinned_mesh_renderer.h"
#include "render/humanoid/cpu_skinning.h"

namespace romscope::render {
namespace {

using test::glContext;
using test::randomRigid;
using test::syntheticMesh;

// palette = posed global × inverse_bind for random posed globals.
std::vector<glm::mat4> randomPalette(const SkinnedMesh& mesh, std::mt19937& rng) {
  std::vector<glm::mat4> palette;
  for (const SkeletonJoint& joint : mesh.joints) {
    palette.push_back(randomRigid(rng, 1.5f) * joint.inverse_bind);
  }
  return palette;
}

TEST_CASE("GPU skinning equals the CPU reference: 64 joints, 4 random weights, 20 poses") {
  glContext();
  const SkinnedMesh mesh = syntheticMesh(kMaxSkinJoints, 3000, 1.0f, 7);
  SkinnedMeshRenderer renderer(mesh);
  CHECK(renderer.vertexCount() == 3000);
  CHECK(renderer.jointCount() == 64);
  std::mt19937 rng(42);
  double worst = 0.0;
  for (int pose = 0; pose < 20; ++pose) {
    const std::vector<glm::mat4> palette = randomPalette(mesh, rng);
    const SkinnedCapture gpu = renderer.captureSkinned(palette);
    REQUIRE(gpu.positions.size() == mesh.vertices.size());
    // the reference: dual-quaternion blending in double (render/humanoid/cpu_skinning)
    std::vector<glm::vec3> positions, normals;
    skinCpu(mesh, palette, &positions, &normals);
    double pose_worst = 0.0;
    double normal_worst = 0.0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const glm::dvec3 error = glm::abs(glm::dvec3(gpu.positions[i]) - glm::dvec3(positions[i]));
      pose_worst = std::max({pose_worst, error.x, error.y, error.z});
      normal_worst = std::max(normal_worst, glm::length(glm::dvec3(gpu.normals[i] - normals[i])));
    }
    CHECK(pose_worst < 1e-4);
    CHECK(normal_worst < 1e-3);
    worst = std::max(worst, pose_worst);
  }
  MESSAGE("synthetic mesh: worst GPU-CPU position error " << worst << " m");
  CHECK(glErrors() == "");
}

TEST_CASE("bind-pose palette (global × inverse_bind = I) leaves the mesh where it is") {
  glContext();
  const SkinnedMesh mesh = syntheticMesh(10, 300, 0.5f, 3);
  SkinnedMeshRenderer renderer(mesh);
  std::vector<glm::mat4> palette;
  for (const SkeletonJoint& joint : mesh.joints)
    palette.push_back(joint.bind_global * joint.inverse_bind);
  const std::vector<glm::vec3> positions = renderer.captureSkinnedPositions(palette);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    REQUIRE(glm::length(positions[i] - mesh.vertices[i].position) < 1e-5f);
  }
}

TEST_CASE("each influence uses its own joint: a single moved joint moves only its vertices") {
  glContext();
  const SkinnedMesh mesh = syntheticMesh(16, 600, 0.5f, 11);
  SkinnedMeshRenderer renderer(mesh);
  std::vector<glm::mat4> palette(16, glm::mat4(1.0f));
  palette[5] = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 1));
  const std::vector<glm::vec3> positions = renderer.captureSkinnedPositions(palette);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const SkinnedVertex& v = mesh.vertices[i];
    float expected_dz = 0.0f;
    for (int k = 0; k < 4; ++k) expected_dz += v.joints[k] == 5 ? v.weights[k] : 0.0f;
    REQUIRE(positions[i].z - v.position.z == doctest::Approx(expected_dz).epsilon(1e-4));
  }
}

TEST_CASE("palettes of the wrong size and meshes the shader cannot hold are refused") {
  glContext();
  const SkinnedMesh mesh = syntheticMesh(8, 30, 0.5f, 5);
  SkinnedMeshRenderer renderer(mesh);
  const std::vector<glm::mat4> short_palette(7, glm::mat4(1.0f));
  CHECK_THROWS_AS(renderer.captureSkinnedPositions(short_palette), romscope::Error);
  const std::vector<glm::mat4> long_palette(kMaxSkinJoints + 1, glm::mat4(1.0f));
  CHECK_THROWS_AS(renderer.captureSkinnedPositions(long_palette), romscope::Error);
  CHECK_THROWS_AS(SkinnedMeshRenderer(syntheticMesh(kMaxSkinJoints + 1, 30, 0.5f, 5)),
                  romscope::Error);
  SkinnedMesh bad = mesh;
  bad.vertices[3].joints.y = 8;
  CHECK_THROWS_AS(SkinnedMeshRenderer{bad}, romscope::Error);
  CHECK(glErrors() == "");
}

TEST_CASE("the GPU skinning pass can be timed") {
  glContext();
  const SkinnedMesh mesh = syntheticMesh(kMaxSkinJoints, 30000, 1.0f, 9);
  SkinnedMeshRenderer renderer(mesh);
  std::mt19937 rng(1);
  const std::vector<glm::mat4> palette = randomPalette(mesh, rng);
  const double ms = renderer.timeGpuSkinningMs(palette, 20);
  MESSAGE("GPU skinning, 30000 vertices x 4 influences: " << ms << " ms per pass");
  CHECK(ms > 0.0);
  CHECK(ms < 1000.0);
}

}  // namespace
}  // namespace romscope::render
