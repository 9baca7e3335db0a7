#include "render/humanoid/md5_weights.h"

#include <algorithm>
#include <cmath>

namespace romscope::render {
namespace {

constexpr double kMinWeight = 1e-4;
constexpr long kBiasUnits = 1000000;  // biases are written with 6 decimals

}  // namespace

std::vector<Influence> finaliseInfluences(std::vector<Influence> in, int max_count) {
  std::vector<Influence> merged;
  for (const Influence& i : in) {
    auto it = std::find_if(merged.begin(), merged.end(),
                           [&](const Influence& m) { return m.joint == i.joint; });
    if (it == merged.end())
      merged.push_back(i);
    else
      it->weight += i.weight;
  }
  std::erase_if(merged, [](const Influence& m) { return !(m.weight >= kMinWeight); });
  std::sort(merged.begin(), merged.end(), [](const Influence& a, const Influence& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
  });
  if (merged.size() > static_cast<std::size_t>(max_count)) merged.resize(max_count);
  double sum = 0;
  for (const Influence& m : merged) sum += m.weight;
  long total = 0;
  for (Influence& m : merged) {
    const long units = std::lround(m.weight / sum * kBiasUnits);
    m.weight = static_cast<double>(units);
    total += units;
  }
  if (!merged.empty()) merged.front().weight += static_cast<double>(kBiasUnits - total);
  std::erase_if(merged, [](const Influence& m) { return m.weight <= 0; });
  for (Influence& m : merged) m.weight /= kBiasUnits;
  return merged;
}

}  // namespace romscope::render
