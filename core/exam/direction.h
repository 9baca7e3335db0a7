#pragma once
// Clinical directions of a joint: each clinical angle of the preset with a normal range gives two
// directions, its positive and its negative motion (flexion and extension separately), and the
// ROM in a direction from the extent of that angle over a trial.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/joints/catalogue.h"
#include "core/measure/rom.h"

namespace romscope {

struct Direction {
  int angle = 0;          // index of the preset's clinical angle
  int sign = 1;           // +1: the angle's positive motion, −1: its negative one
  std::string slug;       // "internal_rotation"
  std::string name;       // "internal rotation"
  double normal_deg = 0;  // the normal ROM in this direction; 0: none
  // A direction read in a plane: the ROM is the largest `angle` over the frames where the angle
  // `plane_angle` lies in [plane_from_deg, plane_to_deg), the interval running up from
  // plane_from_deg and wrapping past 180°. −1: an ordinary direction, read from `angle` alone.
  int plane_angle = -1;
  double plane_from_deg = 0, plane_to_deg = 0;

  bool inPlane(double plane_deg) const;
};

// Angles without a clinical norm (the elbow's carrying angle, the wrist's axial rotation) give
// no direction. Order: the sagittal angle ("flexion/…") first, then the preset's order; positive
// before negative. The ISB shoulder (Y-X-Y: plane of elevation, elevation, axial rotation) gives
// the six directions the standards grade: flexion, extension, abduction and adduction are the
// elevation in the quadrant of planes around each (flexion plane ±45°, …), then internal and
// external rotation.
std::vector<Direction> jointDirections(const JointPreset& preset);
// By slug or name, case-insensitive, '_', '-' and ' ' alike; nullopt when the joint has none.
std::optional<Direction> findDirection(const JointPreset& preset, std::string_view text);
std::string directionSlug(std::string_view name);  // "internal rotation" → "internal_rotation"

struct DirectionRom {
  double rom_deg = 0;
  bool confined = false;  // the motion stayed on the opposite side of neutral
};
// ROM in a direction from the angle's extent over the trial. Positive direction:
// max(0, max − max(min, 0)); a trial confined to one side of neutral (CN-2016 C.7 note 2: wrist
// between 10° and 50° of flexion) gives 40° of flexion, and 0° and confined = true for extension.
DirectionRom directionRom(const Direction& direction, double min_deg, double max_deg);

}  // namespace romscope
