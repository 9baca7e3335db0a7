// The humanoid through the GPU: skinning against the CPU reference under random joint rotations,
// an elbow flexion seen as a moving forearm silhouette, and the full scene at 1280×720.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "gl_test_support.h"
#include "render/gl/frames.h"
#include "render/gl/gl_error.h"
#include "render/gl/humanoid_scene.h"
#include "render/gl/offscreen.h"
#include "render/gl/skinned_mesh_renderer.h"
#include "render/humanoid/cpu_skinning.h"
#include "render/humanoid/pose.h"

namespace romscope::render {
namespace {

using test::glContext;
using test::humanoidMesh;
using test::partIndex;

// Set ROMSCOPE_RENDER_GL_ARTIFACTS=<dir> to keep the rendered images (CI artifacts, eyeballing).
void keepImage(const std::string& name, int w, int h, const std::vector<std::uint8_t>& rgba) {
  const char* dir = std::getenv("ROMSCOPE_RENDER_GL_ARTIFACTS");
  if (dir != nullptr && *dir != '\0') writePng(std::string(dir) + "/" + name, w, h, rgba);
}

glm::mat3 randomRotation(std::mt19937& rng, float max_deg) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  glm::vec3 axis(unit(rng), unit(rng), unit(rng));
  if (glm::length(axis) < 1e-3f) axis = glm::vec3(1, 0, 0);
  return glm::mat3(
      glm::rotate(glm::mat4(1.0f), glm::radians(max_deg * unit(rng)), glm::normalize(axis)));
}

TEST_CASE("humanoid: GPU skinning equals skinCpu under 20 random poses") {
  glContext();
  const SkinnedMesh& mesh = humanoidMesh();
  REQUIRE(mesh.joints.size() <= static_cast<std::size_t>(kMaxSkinJoints));
  SkinnedMeshRenderer renderer(mesh);
  std::mt19937 rng(2024);
  double worst = 0.0;
  for (int pose_index = 0; pose_index < 20; ++pose_index) {
    SkeletonPose pose = bindPose(mesh);
    for (glm::mat3& rotation : pose.local_rotation) rotation = randomRotation(rng, 60.0f);
    const std::vector<glm::mat4> palette = skinningPalette(mesh, pose);
    std::vector<glm::vec3> cpu_positions;
    std::vector<glm::vec3> cpu_normals;
    skinCpu(mesh, palette, &cpu_positions, &cpu_normals);
    const SkinnedCapture gpu = renderer.captureSkinned(palette);
    REQUIRE(gpu.positions.size() == cpu_positions.size());
    double pose_worst = 0.0;
    double normal_worst = 0.0;
    for (std::size_t i = 0; i < cpu_positions.size(); ++i) {
      const glm::vec3 error = glm::abs(gpu.positions[i] - cpu_positions[i]);
      pose_worst = std::max<double>({pose_worst, error.x, error.y, error.z});
      normal_worst = std::max<double>(normal_worst, glm::length(gpu.normals[i] - cpu_normals[i]));
    }
    CHECK(pose_worst < 1e-4);
    CHECK(normal_worst < 1e-3);
    worst = std::max(worst, pose_worst);
  }
  MESSAGE("humanoid (" << mesh.vertices.size() << " vertices, " << mesh.joints.size()
                       << " joints): worst GPU-CPU position error " << worst << " m");
  CHECK(glErrors() == "");
}

struct Mask {
  std::vector<bool> on;
  int count = 0;
  glm::dvec2 centroid{0.0};  // pixels, x right, y down
};

Mask whiteMask(const std::vector<std::uint8_t>& rgba, int w, int h) {
  Mask mask;
  mask.on.resize(static_cast<std::size_t>(w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = rgba.data() + (y * w + x) * 4;
      if (p[0] > 200 && p[1] > 200 && p[2] > 200) {
        mask.on[static_cast<std::size_t>(y * w + x)] = true;
        ++mask.count;
        mask.centroid += glm::dvec2(x + 0.5, y + 0.5);
      }
    }
  }
  if (mask.count > 0) mask.centroid /= static_cast<double>(mask.count);
  return mask;
}

double intersectionOverUnion(const Mask& a, const Mask& b) {
  int both = 0;
  int either = 0;
  for (std::size_t i = 0; i < a.on.size(); ++i) {
    both += (a.on[i] && b.on[i]) ? 1 : 0;
    either += (a.on[i] || b.on[i]) ? 1 : 0;
  }
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

TEST_CASE("humanoid: 90° right elbow flexion swings the forearm silhouette forward and up") {
  glContext();
  const SkinnedMesh& mesh = humanoidMesh();
  const int forearm = partIndex(mesh, "forearm_R");
  const int hand = partIndex(mesh, "hand_R");
  const int elbow = mesh.jointIndex("elbow_R");
  REQUIRE(forearm >= 0);
  REQUIRE(hand >= 0);
  REQUIRE(elbow >= 0);
  SkinnedMeshRenderer renderer(mesh);

  // Part-ID pass: the right forearm and hand white, everything else black, on blue.
  SkinStyle style;
  style.unlit = true;
  style.part_colours.fill(glm::vec3(0.0f));
  style.part_colours[static_cast<std::size_t>(forearm)] = glm::vec3(1.0f);
  style.part_colours[static_cast<std::size_t>(hand)] = glm::vec3(1.0f);

  // Orthographic camera on the character's right (GL −X) looking at the elbow: image right is
  // anterior (GL +Z), image up is superior; 256 px per metre.
  constexpr int kSize = 256;
  constexpr double kPixelsPerMetre = kSize / 1.0;
  const glm::mat4 model = md5ToWorld();
  const glm::vec3 elbow_world = glm::vec3(model * glm::vec4(mesh.joints[elbow].bind_position, 1));
  const glm::mat4 view =
      glm::lookAt(elbow_world + glm::vec3(-3, 0, 0), elbow_world, glm::vec3(0, 1, 0));
  const glm::mat4 projection = glm::ortho(-0.5f, 0.5f, -0.5f, 0.5f, 0.1f, 10.0f);
  OffscreenTarget target(kSize, kSize);

  auto render = [&](const std::vector<glm::mat4>& palette, const std::string& name) {
    target.bind();
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    renderer.draw(view, projection, model, palette, style);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    const std::vector<std::uint8_t> rgba = readPixelsRgba(kSize, kSize);
    keepImage(name, kSize, kSize, rgba);
    OffscreenTarget::bindDefault();
    return whiteMask(rgba, kSize, kSize);
  };

  const SkeletonPose neutral_pose = bindPose(mesh);
  const JointPreset preset = jointPreset(Joint::Elbow, Side::Right);
  const std::optional<Eigen::Vector3d> raw = rawFromClinical(preset, Eigen::Vector3d(90, 0, 0));
  REQUIRE(raw.has_value());
  SkeletonPose flexed_pose = bindPose(mesh);
  applyJointAngles(mesh, preset, *raw, &flexed_pose);

  const Mask neutral = render(skinningPalette(mesh, neutral_pose), "elbow_neutral.png");
  const Mask flexed = render(skinningPalette(mesh, flexed_pose), "elbow_flexed_90.png");
  CHECK(glErrors() == "");
  // Forearm (0.25 m) + hand (0.18 m) side-on: a few thousand pixels in either pose.
  REQUIRE(neutral.count > 1000);
  REQUIRE(flexed.count > 1000);
  CHECK(std::abs(flexed.count - neutral.count) < 0.3 * neutral.count);

  const glm::dvec2 centre(kSize / 2.0, kSize / 2.0);  // the elbow
  const glm::dvec2 before = neutral.centroid - centre;
  const glm::dvec2 after = flexed.centroid - centre;
  MESSAGE("forearm+hand centroid from the elbow (px, x anterior, y down): neutral ("
          << before.x << ", " << before.y << "), flexed (" << after.x << ", " << after.y
          << "), IoU " << intersectionOverUnion(neutral, flexed));
  // Neutral: hanging below the elbow. Flexed: in front of it, at about elbow height.
  CHECK(before.y > 0.12 * kPixelsPerMetre);
  CHECK(std::abs(before.x) < 0.3 * before.y);
  CHECK(after.x > 0.12 * kPixelsPerMetre);
  CHECK(std::abs(after.y) < 0.3 * after.x);
  // A 90° swing about the elbow: the centroid turns by ~90° and keeps its distance.
  const double turn =
      std::acos(glm::dot(before, after) / (glm::length(before) * glm::length(after)));
  CHECK(glm::degrees(turn) == doctest::Approx(90.0).epsilon(0.12));
  CHECK(glm::length(after) == doctest::Approx(glm::length(before)).epsilon(0.15));
  // Projected CPU-skinned vertex centroids of the two parts move by about as much.
  auto vertexCentroid = [&](const SkeletonPose& pose) {
    std::vector<glm::vec3> positions;
    skinCpu(mesh, skinningPalette(mesh, pose), &positions, nullptr);
    glm::dvec3 sum(0.0);
    int count = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const auto part = static_cast<int>(mesh.vertices[i].part);
      if (part != forearm && part != hand) continue;
      sum += glm::dvec3(positions[i]);
      ++count;
    }
    return sum / static_cast<double>(count);
  };
  const glm::dvec3 moved = vertexCentroid(flexed_pose) - vertexCentroid(neutral_pose);
  // MD5 → image: anterior (−Y) is +x, superior (+Z) is −y.
  const glm::dvec2 expected(-moved.y * kPixelsPerMetre, -moved.z * kPixelsPerMetre);
  const glm::dvec2 observed = flexed.centroid - neutral.centroid;
  CHECK(observed.x > 0.0);  // forward
  CHECK(observed.y < 0.0);  // up
  CHECK(glm::length(observed - expected) < 0.3 * glm::length(expected));
  CHECK(intersectionOverUnion(neutral, flexed) < 0.25);
}

TEST_CASE("humanoid: the full scene at 1280x720 draws without GL errors, and its cost") {
  glContext();
  const SkinnedMesh& mesh = humanoidMesh();
  HumanoidScene scene(mesh);
  constexpr int kW = 1280;
  constexpr int kH = 720;
  OffscreenTarget target(kW, kH);
  target.bind();
  const JointPreset preset = jointPreset(Joint::Elbow, Side::Right);
  SkeletonPose pose = bindPose(mesh);
  applyJointAngles(mesh, preset, *rawFromClinical(preset, Eigen::Vector3d(110, 0, 0)), &pose);
  const std::vector<glm::mat4> palette = skinningPalette(mesh, pose);
  const std::vector<glm::mat4> neutral = skinningPalette(mesh, bindPose(mesh));
  const int elbow = drivenJoint(mesh, Joint::Elbow, Side::Right);
  REQUIRE(elbow >= 0);
  const std::vector<glm::mat4> globals = jointGlobals(mesh, pose);
  SceneInput in;
  in.palette = palette;
  in.neutral_palette = neutral;
  in.highlighted_part = partIndex(mesh, "forearm_R");
  in.gizmo = isbGizmoFrame(globals[static_cast<std::size_t>(elbow)]);
  // Flexion about the elbow's ISB Z (right = MD5 −X) from the forearm's neutral direction (down).
  in.arc = RomArc{mesh.joints[static_cast<std::size_t>(elbow)].bind_position,
                  glm::vec3(-1, 0, 0),
                  glm::vec3(0, 0, -1),
                  0.0f,
                  110.0f,
                  0.2f};
  in.show = SceneShow{true, true, true, true, true};
  scene.draw(in, 0, 0, kW, kH);
  CHECK(glErrors() == "");
  glFinish();
  constexpr int kFrames = 10;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) scene.draw(in, 0, 0, kW, kH);
  glFinish();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      kFrames;
  const std::vector<std::uint8_t> rgba = readPixelsRgba(kW, kH);
  keepImage("scene_1280x720.png", kW, kH, rgba);
  in.show.ghost = false;
  scene.draw(in, 0, 0, kW, kH);
  keepImage("scene_1280x720_no_ghost.png", kW, kH, readPixelsRgba(kW, kH));
  const double skinning_ms = scene.meshRenderer().timeGpuSkinningMs(palette, 50);
  MESSAGE("on " << glRendererString() << ": scene draw 1280x720 " << ms
                << " ms/frame; GPU skinning pass (" << mesh.vertices.size() << " vertices) "
                << skinning_ms << " ms");
  // The figure covers a fair share of the frame, centred horizontally.
  int figure = 0;
  double sum_x = 0.0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = rgba.data() + (y * kW + x) * 4;
      if (p[0] > 90 && p[0] > p[2] + 15) {  // warm body tones, not the blue-grey background
        ++figure;
        sum_x += x;
      }
    }
  }
  CHECK(figure > kW * kH / 50);
  CHECK(sum_x / std::max(figure, 1) == doctest::Approx(kW / 2.0).epsilon(0.2));
  OffscreenTarget::bindDefault();
  CHECK(glErrors() == "");
}

}  // namespace
}  // namespace romscope::render
