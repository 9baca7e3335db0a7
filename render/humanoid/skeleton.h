#pragma once
// The humanoid's joint table (docs/humanoid.md §5.2): names, parents and bind positions in the MD5
// frame (metres; Z up, facing −Y, the character's left on +X, origin on the floor between the
// feet). Bind pose = anatomical position, so every joint orientation is the identity.
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace romscope::render {

struct HumanoidSpec {
  double stature_m = 1.75;
  double grid_spacing_m = 0.011;  // marching-cubes cell of the skin (sets the triangle count)
};

struct HumanoidJoint {
  std::string name;
  int parent = -1;  // index of an earlier joint
  glm::dvec3 position{0.0};
};

// Parents first; every subtree is contiguous, so a depth-first walk gives the same order.
std::vector<HumanoidJoint> humanoidSkeleton(const HumanoidSpec& spec = {});
int findHumanoidJoint(const std::vector<HumanoidJoint>& joints, std::string_view name);  // −1

}  // namespace romscope::render
