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

// The ISB shoulder's plane of elevation: 0° the abduction plane, 90° the flexion plane, −90°
// behind the abduction plane (extension), ±180° across the front of the body (adduction).
bool isbShoulder(const JointPreset& preset) {
  return preset.joint == Joint::Shoulder && preset.mode == AngleMode::Isb &&
         preset.angles[0].column == "plane_of_elevation_deg";
}

std::vector<Direction> shoulderDirections(const JointPreset& preset) {
  const ClinicalAngle& rotation = preset.angles[2];
  const JointPreset planar = jointPreset(Joint::Shoulder, preset.side, AngleMode::Paper);
  const auto normal = [&](std::string_view motion) {
    for (const ClinicalAngle& a : planar.angles) {
      if (a.positive == motion) return a.normal.positive_deg;
      if (a.negative == motion) return a.normal.negative_deg;
    }
    return 0.0;
  };
  struct Quadrant {
    const char* name;
    double from, to;
  };
  const Quadrant quadrants[] = {{"flexion", 45, 135},
                                {"extension", -135, -45},
                                {"abduction", -45, 45},
                                {"adduction", 135, -135}};
  std::vector<Direction> out;
  for (const Quadrant& q : quadrants) {
    Direction d{1, 1, directionSlug(q.name), q.name, normal(q.name), 0, q.from, q.to};
    out.push_back(std::move(d));
  }
  out.push_back(
      {2, 1, directionSlug(rotation.positive), rotation.positive, rotation.normal.positive_deg});
  out.push_back(
      {2, -1, directionSlug(rotation.negative), rotation.negative, rotation.normal.negative_deg});
  return out;
}

}  // namespace

bool Direction::inPlane(double plane_deg) const {
  if (!std::isfinite(plane_deg)) return false;
  if (plane_from_deg <= plane_to_deg)
    return plane_deg >= plane_from_deg && plane_deg < plane_to_deg;
  return plane_deg >= plane_from_deg || plane_deg < plane_to_deg;  // wraps past 180°
}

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
  if (isbShoulder(preset)) return shoulderDirections(preset);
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
      out.push_back({k, sign, directionSlug(name), name,
                     sign > 0 ? a.normal.positive_deg : a.normal.negative_deg});
    }
  }
  return out;
}

bool hasNormalRange(const JointPreset& preset, int k) {
  for (const Direction& d : jointDirections(preset))
    if (d.angle == k && d.normal_deg > 0) return true;
  return false;
}

int primaryAngle(const JointPreset& preset) {
  const std::vector<Direction> directions = jointDirections(preset);
  return directions.empty() ? 0 : directions.front().angle;
}

std::optional<Direction> findDirection(const JointPreset& preset, std::string_view text) {
  const std::string slug = directionSlug(text);
  for (const Direction& d : jointDirections(preset))
    if (d.slug == slug) return d;
  return std::nullopt;
}

DirectionReading directionReading(Joint joint, const Direction& direction, double min_deg,
                                  double max_deg) {
  if (!std::isfinite(min_deg) || !std::isfinite(max_deg) || min_deg > max_deg) return {};
  if (direction.plane_angle >= 0) return {std::max(0.0, max_deg), false};
  const double deg = direction.sign > 0 ? max_deg : -min_deg;
  return {deg, readingConfined(joint, direction.slug, deg)};
}

// Half-up rounding to whole degrees, as the grading's band lookup: a reading confined by note (2)
// rounds below the table's zero.
bool readingConfined(Joint joint, std::string_view direction_slug, double reading_deg) {
  switch (joint) {
    case Joint::Shoulder:
    case Joint::Wrist:
    case Joint::Hip:
    case Joint::Ankle:
      return reading_deg < -0.5;
    case Joint::Elbow:  // flexion never above 90°, or the least flexion never below it
      if (direction_slug == "flexion") return reading_deg < 89.5;
      if (direction_slug == "extension") return reading_deg < -90.5;
      return false;  // pronation and supination: C.7 has no table
    default:
      return false;  // knee (the deficit), neck and waist (not graded)
  }
}

double storedReadingDeg(const Measurement& m) {
  const double near = std::min(std::abs(m.min_deg), std::abs(m.max_deg));
  const double far = std::max(std::abs(m.min_deg), std::abs(m.max_deg));
  const bool one_side = m.min_deg * m.max_deg >= 0;
  if (one_side && m.confined && m.rom_deg == 0) return -near;  // before: 0, confined
  if (one_side && near > 0 && std::abs(m.rom_deg - (far - near)) < 1e-6) return far;  // the arc
  return m.rom_deg;
}

DirectionReading measurementReading(Joint joint, const Measurement& m) {
  const double deg = storedReadingDeg(m);
  return {deg, readingConfined(joint, m.direction, deg)};
}

}  // namespace romscope
