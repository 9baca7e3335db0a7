#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

int SkinnedMesh::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace romscope::render
