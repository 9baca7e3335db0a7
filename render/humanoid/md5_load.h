#pragma once
// md5mesh → SkinnedMesh through assimp 5.2.5 (docs/humanoid.md §2): all mesh blocks concatenated
// (part = block index), bones mapped by name onto the joint nodes under <MD5_Hierarchy>, the
// four largest weights kept and renormalised. Model space = MD5 space (root rotation dropped).
#include <string>

#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

// Both throw romscope::Error (kind input) naming the file (or name_for_errors) and assimp's message on any
// failure: missing or unparsable file, no meshes, no bones, more than kMaxSkinJoints joints.
SkinnedMesh loadSkinnedMesh(const std::string& path);
SkinnedMesh loadSkinnedMeshFromMemory(const std::string& md5_text,
                                      const std::string& name_for_errors);

}  // namespace romscope::render
