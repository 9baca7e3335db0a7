#include "core/exam/direction.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace romscope {
namespace {

// The sagittal angle ("flexion/extension", "dorsiflexion/plantarflexion") leads the exam.
bool sagittal(const ClinicalAngle& angle) {
  return angle.name.find("flexion/") != std::string::npos;
}

}  // namespace

std::string directionSlug(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == ' ' || c == '-' || c == '/') c = '_';
  }
  return out;
}

// Order: the sagittal angle first, then the preset's order; positive before negative. A motion
// without a name (the shoulder's elevation has no negative) gives no direction.
std::vector<Direction> jointDirections(const JointPreset& preset) {
  std::vector<int> order = {0, 1, 2};
  std::stable_partition(order.begin(), order.end(), [&](int k) {
    return sagittal(preset.angles[static_cast<std::size_t>(k)]);
  });
  std::vector<Direction> out;
  for (int k : order) {
    const ClinicalAngle& a = preset.angles[static_cast<std::size_t>(k)];
    if (!(a.normal.positive_deg > 0) && !(a.normal.negative_deg > 0)) continue;
    for (int sign : {1, -1}) {
      const std::string& name = sign > 0 ? a.positive : a.negative;
      if (name.empty()) continue;
      out.push_back({k, sign, directionSlug(name), name});
    }
  }
  return out;
}

std::optional<Direction> findDirection(const JointPreset& preset, std::string_view text) {
  const std::string slug = directionSlug(text);
  for (const Direction& d : jointDirections(preset))
    if (d.slug == slug) return d;
  return std::nullopt;
}

// The negative direction is the positive one of the mirrored extent [−max, −min].
DirectionRom directionRom(const Direction& direction, double min_deg, double max_deg) {
  if (!std::isfinite(min_deg) || !std::isfinite(max_deg) || min_deg > max_deg) return {};
  const double lo = direction.sign > 0 ? min_deg : -max_deg;
  const double hi = direction.sign > 0 ? max_deg : -min_deg;
  DirectionRom out;
  out.rom_deg = std::max(0.0, hi - std::max(lo, 0.0));
  out.confined = hi <= 0 && lo < 0;
  return out;
}

}  // namespace romscope
