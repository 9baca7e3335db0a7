#pragma once
// Skin weights by segment membership and axial coordinate (docs/humanoid.md §5.5): along a
// segment's axis the influence passes from one joint to the next through smoothstep blend zones
// centred on the joints, never by distance to the nearest bone.
#include <glm/glm.hpp>
#include <vector>

namespace romscope::render {

struct Influence {
  int joint = 0;
  double weight = 0;
};

// joints[k] drives the stretch between breaks[k−1] and breaks[k] (s measured from origin along
// axis); the hand-over at breaks[k] is smoothstep over ±half_widths[k].
struct AxialWeights {
  glm::dvec3 origin{0.0};
  glm::dvec3 axis{0, 0, 1};
  std::vector<int> joints;  // breaks.size() + 1
  std::vector<double> breaks;
  std::vector<double> half_widths;
};

AxialWeights rigidWeights(int joint);
std::vector<Influence> evaluateWeights(const AxialWeights& weights, const glm::dvec3& position);

// Merge, drop < 1e-4, keep the largest max_count, renormalise and quantise to 1e-6 with the
// rounding residue in the largest, so that the "%.6f" biases sum to exactly 1. Largest first.
std::vector<Influence> finaliseInfluences(std::vector<Influence> influences, int max_count);

}  // namespace romscope::render
