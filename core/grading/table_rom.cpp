#include "core/grading/table_rom.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace romscope::grading {
namespace {

double readingOr(const DegreesByDirection& readings, std::string_view direction, double fallback) {
  const auto it = readings.find(std::string(direction));
  return it != readings.end() ? it->second : fallback;
}

// "wrist flexion/extension: …"
[[noreturn]] void refuse(const cn2016::JointTable& joint, const cn2016::DirectionTable& d,
                         const char* why) {
  throw GradeError(std::string(jointName(joint.joint)) + " " + std::string(d.direction) + "/" +
                   std::string(d.opposite) + ": " + why);
}

}  // namespace

int roundedDeg(double deg) {
  return static_cast<int>(std::floor(std::clamp(deg, -1000.0, 1000.0) + 0.5));
}

TableRom tableRom(const cn2016::JointTable& joint, const cn2016::DirectionTable& d,
                  const DegreesByDirection& readings) {
  const bool flexion = d.direction == "flexion";
  switch (joint.frame) {
    case cn2016::TableFrame::ElbowNinety: {
      // the arc [least, greatest flexion] seen from 90°: flexion above it, extension below it
      const double greatest = readingOr(readings, "flexion", 90);
      const double least = -readingOr(readings, "extension", 0);  // the least flexion reached
      if (least > greatest)
        refuse(joint, d, "the least flexion (extension) is beyond the greatest flexion");
      if (flexion) return {(greatest - 90) - std::max(least - 90, 0.0), true};
      return {(90 - least) - std::max(90 - greatest, 0.0), true};
    }
    case cn2016::TableFrame::KneeDeficit: {
      const double greatest = readingOr(readings, "flexion", 0);
      const double extension = readingOr(readings, "extension", 0);
      if (-extension > greatest)
        refuse(joint, d, "the extension deficit is beyond the greatest flexion");
      return {flexion ? greatest : extension, false};
    }
    case cn2016::TableFrame::Neutral:
      break;
  }
  // the axis's extent is [−opposite, this]; a negative reading never reached neutral
  const double here = readingOr(readings, d.direction, 0);
  const double there = readingOr(readings, d.opposite, 0);
  if (here + there < 0) refuse(joint, d, "both readings stop short of neutral: no motion left");
  return {here - std::max(-there, 0.0), true};
}

}  // namespace romscope::grading
