#pragma once
// Skinning on the CPU: the reference the GPU path is checked against (docs/humanoid.md §3.3,
// §3.4). Dual-quaternion blending (Kavan et al. 2008) is what the shader does: each bone's rigid
// transform as a unit dual quaternion, blended with the weights (signs aligned to the first
// influence), normalised, applied to the position and, its rotation alone, to the normal. It
// keeps a twisted or bent cross-section's size where a linear blend of matrices shrinks it
// (cos(θ/2) at a 50/50 blend of a twist θ). Linear blending is kept for comparison.
#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

enum class SkinningMethod { DualQuaternion, LinearBlend };

// real: the rotation quaternion (x, y, z, w); dual: ½·(0, t)·real.
struct DualQuaternion {
  std::array<double, 4> real{0, 0, 0, 1};
  std::array<double, 4> dual{0, 0, 0, 0};
};

// The rigid part of a bone matrix (rotation and translation; any scale is not representable and
// is lost): what the GPU palette holds per joint.
DualQuaternion toDualQuaternion(const glm::mat4& rigid);

// palette: one matrix per SkinnedMesh joint (skinningPalette()). positions (and normals, when
// not null) are resized to the vertex count. Throws std::out_of_range for a joint index beyond
// the palette.
void skinCpu(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
             std::vector<glm::vec3>* positions, std::vector<glm::vec3>* normals,
             SkinningMethod method = SkinningMethod::DualQuaternion);

}  // namespace romscope::render
