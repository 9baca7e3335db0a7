#pragma once
// The procedural humanoid md5mesh (docs/humanoid.md §5): skeleton, one closed shell per body
// segment (one md5 mesh block each, shader = segment name), skin weights, and the text writer.
// Output is deterministic ("%.6f", no time stamps): assets/humanoid.md5mesh is its bytes.
#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/humanoid/md5_weights.h"
#include "render/humanoid/skeleton.h"

namespace romscope::render {

struct HumanoidVertex {
  glm::dvec3 position{0.0};           // intended bind position (model space)
  glm::dvec2 uv{0.0};                 // GL orientation; the file stores (u, 1 − v)
  std::vector<Influence> influences;  // 1–4, biases quantised to 1e-6, summing to exactly 1
};

struct HumanoidPart {
  std::string name;  // shader name, no '.'
  std::vector<HumanoidVertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // clockwise seen from outside
};

struct HumanoidModel {
  std::vector<HumanoidJoint> joints;
  std::vector<HumanoidPart> parts;
};

HumanoidModel buildHumanoid(const HumanoidSpec& spec = {});
std::string md5meshText(const HumanoidModel& model);

std::string generateHumanoidMd5(const HumanoidSpec& spec = {});
// Writes through a temporary file and a rename; throws std::runtime_error naming the path.
void writeHumanoidMd5(const std::string& path, const HumanoidSpec& spec = {});

}  // namespace romscope::render
