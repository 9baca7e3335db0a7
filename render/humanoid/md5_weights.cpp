#include "render/humanoid/md5_weights.h"

#include <algorithm>
#include <cmath>

namespace romscope::render {
namespace {

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

constexpr double kMinWeight = 1e-4;
constexpr long kBiasUnits = 1000000;  // biases are written with 6 decimals

}  // namespace

AxialWeights rigidWeights(int joint) {
  AxialWeights w;
  w.joints = {joint};
  return w;
}

std::vector<Influence> evaluateWeights(const AxialWeights& w, const glm::dvec3& position) {
  const double s = glm::dot(position - w.origin, w.axis);
  std::vector<Influence> out;
  // t_k rises from 0 to 1 across break k; joint k gets t_{k−1} − t_k (telescopes to 1)
  double previous = 1.0;
  for (std::size_t k = 0; k < w.joints.size(); ++k) {
    const double t = k < w.breaks.size() ? smoothstep(w.breaks[k] - w.half_widths[k],
                                                      w.breaks[k] + w.half_widths[k], s)
                                         : 0.0;
    const double weight = std::max(0.0, previous - t);
    if (weight > 0) out.push_back({w.joints[k], weight});
    previous = t;
  }
  return out;
}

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
