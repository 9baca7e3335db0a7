#pragma once
// Linear blend skinning on the CPU: the reference the GPU path is checked against
// (docs/humanoid.md §3.4). p' = Σ w·M·p accumulated in double; n' = normalise(Σ w·mat3(M)·n).
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

// palette: one matrix per SkinnedMesh joint (skinningPalette()). positions (and normals, when
// not null) are resized to the vertex count.
void skinCpu(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
             std::vector<glm::vec3>* positions, std::vector<glm::vec3>* normals);

}  // namespace romscope::render
