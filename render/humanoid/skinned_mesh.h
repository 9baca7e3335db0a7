#pragma once
// The humanoid as the renderer and the CPU reference see it: an indexed triangle mesh whose
// vertices carry up to four (joint, weight) influences, and the skeleton they refer to.
// Everything is in MD5 model space (metres; Z up, the character faces −Y, its left is +X);
// assimp's root rotation is not applied here (the scene applies one model matrix).
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

namespace romscope::render {

inline constexpr int kMaxInfluences = 4;
inline constexpr int kMaxSkinJoints = 64;  // the shader's bone array (GL 3.3 minimum ≈ 60 mat4)

// One GPU vertex; joints index SkinnedMesh::joints (not assimp's per-mesh bone list).
struct SkinnedVertex {
  glm::vec3 position{0.0f};  // bind pose
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::ivec4 joints{0};
  glm::vec4 weights{0.0f};  // sum to 1; unused slots weight 0, joint 0
  std::uint32_t part = 0;   // the segment the vertex belongs to (SkinnedMesh::parts), for colour
};
static_assert(sizeof(SkinnedVertex) == 60, "SkinnedVertex is uploaded as is");

struct SkeletonJoint {
  std::string name;
  int parent = -1;  // index of an earlier joint, −1 for the root
  glm::vec3 bind_position{0.0f};  // model space
  glm::mat4 bind_global{1.0f};    // model-space bind transform
  glm::mat4 inverse_bind{1.0f};   // inverse(bind_global): mesh space → joint space
};

struct SkinnedMesh {
  std::vector<SkinnedVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise from outside (GL default)
  std::vector<SkeletonJoint> joints;   // every joint, parents before children
  std::vector<std::string> parts;      // segment names (the md5 mesh blocks' shaders)
  int jointIndex(const std::string& name) const;  // −1 when absent
};

}  // namespace romscope::render
