#pragma once
// Skin weights (docs/humanoid.md §5.5): a vertex's (joint, weight) influences and how they are
// made fit to be written (at most four, six decimals, summing to exactly 1).
#include <glm/glm.hpp>
#include <vector>

namespace romscope::render {

struct Influence {
  int joint = 0;
  double weight = 0;
};

// Merge, drop < 1e-4, keep the largest max_count, renormalise and quantise to 1e-6 with the
// rounding residue in the largest, so that the "%.6f" biases sum to exactly 1. Largest first.
std::vector<Influence> finaliseInfluences(std::vector<Influence> influences, int max_count);

}  // namespace romscope::render
