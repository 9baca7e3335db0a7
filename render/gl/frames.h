#pragma once
// The frames the renderer moves between. The humanoid lives in MD5 model space (metres, Z up,
// facing −Y, its left on +X); GL world space is Y up with the character facing +Z.
#include <glm/glm.hpp>

namespace romscope::render {

// MD5 model space → GL world: (x, y, z) → (x, z, −y), assimp's MD5 root rotation.
inline glm::mat4 md5ToWorld() {
  return glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0),
                   glm::vec4(0, 0, 0, 1));
}

// ISB segment axes (X anterior, Y superior, Z right) as MD5 model-space directions for a joint
// whose bind orientation is the identity: anterior −Y, superior +Z, right −X.
inline glm::mat4 isbAxesInMd5() {
  return glm::mat4(glm::vec4(0, -1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(-1, 0, 0, 0),
                   glm::vec4(0, 0, 0, 1));
}

// A gizmo frame (columns: ISB X, Y, Z, origin) for a joint's model-space global transform.
inline glm::mat4 isbGizmoFrame(const glm::mat4& joint_global) {
  return joint_global * isbAxesInMd5();
}

}  // namespace romscope::render
