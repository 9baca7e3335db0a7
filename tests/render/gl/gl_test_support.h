#pragma once
// Shared by the GL tests: one hidden 3.3 core context per test binary, and a synthetic skinned
// mesh with random bind frames and four random influences per vertex.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <string>
#include <vector>

#include "render/gl/gl_context.h"
#include "render/humanoid/md5_generator.h"
#include "render/humanoid/md5_load.h"
#include "render/humanoid/skinned_mesh.h"

namespace romscope::render::test {

inline HiddenGlContext& glContext() {
  static HiddenGlContext context(64, 64);
  context.makeCurrent();
  return context;
}

// The project's procedural humanoid, generated and loaded through assimp once per test binary.
inline const SkinnedMesh& humanoidMesh() {
  static const SkinnedMesh mesh = loadSkinnedMeshFromMemory(generateHumanoidMd5(), "humanoid");
  return mesh;
}

inline int partIndex(const SkinnedMesh& mesh, const std::string& name) {
  for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
    if (mesh.parts[i] == name) return static_cast<int>(i);
  }
  return -1;
}

inline glm::mat4 randomRigid(std::mt19937& rng, float max_translation) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  glm::vec3 axis(unit(rng), unit(rng), unit(rng));
  if (glm::length(axis) < 1e-3f) axis = glm::vec3(0, 0, 1);
  const float angle = unit(rng) * 3.14159265f;
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis));
  m[3] = glm::vec4(unit(rng) * max_translation, unit(rng) * max_translation,
                   unit(rng) * max_translation, 1.0f);
  return m;
}

// joint_count joints (a chain), vertex_count vertices (a multiple of 3) in ±extent, each with four
// distinct random joints and random weights summing to 1.
inline SkinnedMesh syntheticMesh(int joint_count, int vertex_count, float extent,
                                 std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> positive(0.05f, 1.0f);
  std::uniform_int_distribution<int> joint_pick(0, joint_count - 1);
  SkinnedMesh mesh;
  for (int j = 0; j < joint_count; ++j) {
    SkeletonJoint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = j - 1;
    joint.bind_global = randomRigid(rng, extent);
    joint.bind_position = glm::vec3(joint.bind_global[3]);
    joint.inverse_bind = glm::inverse(joint.bind_global);
    mesh.joints.push_back(joint);
  }
  mesh.parts = {"a", "b", "c"};
  for (int i = 0; i < vertex_count; ++i) {
    SkinnedVertex v;
    v.position = extent * glm::vec3(unit(rng), unit(rng), unit(rng));
    v.normal = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + glm::vec3(0, 0, 2));
    int picked[4];
    for (int k = 0; k < 4; ++k) {
      bool repeated = true;
      while (repeated) {
        picked[k] = joint_pick(rng);
        repeated = false;
        for (int m = 0; m < k; ++m) repeated = repeated || picked[m] == picked[k];
      }
    }
    v.joints = glm::ivec4(picked[0], picked[1], picked[2], picked[3]);
    v.weights = glm::vec4(positive(rng), positive(rng), positive(rng), positive(rng));
    v.weights /= v.weights.x + v.weights.y + v.weights.z + v.weights.w;
    v.part = static_cast<std::uint32_t>(i % 3);
    mesh.vertices.push_back(v);
    mesh.indices.push_back(static_cast<std::uint32_t>(i));
  }
  return mesh;
}

// Σ w_i · M_i · p in double: the independent reference for the GPU's linear blend skinning.
inline glm::dvec3 referenceSkin(const SkinnedVertex& v, const std::vector<glm::mat4>& palette) {
  glm::dvec3 sum(0.0);
  for (int k = 0; k < 4; ++k) {
    const glm::dmat4 m(palette[static_cast<std::size_t>(v.joints[k])]);
    sum +=
        static_cast<double>(v.weights[k]) * glm::dvec3(m * glm::dvec4(glm::dvec3(v.position), 1.0));
  }
  return sum;
}

}  // namespace romscope::render::test
