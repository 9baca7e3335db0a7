#pragma once
// Clinical directions of a joint: each clinical angle of the preset with a normal range gives two
// directions, its positive and its negative motion (flexion and extension separately), and the
// ROM in a direction from the extent of that angle over a trial.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/exam/exam_record.h"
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
// Whether angle k has a clinical normal range: a direction of it with a normal ROM. The ISB
// shoulder's plane of elevation has none (it says where the arm is raised, not how far).
bool hasNormalRange(const JointPreset& preset, int k);
// The one angle a single-angle view shows (the ROM arc and the normal range on the body, the
// camera's framing, presentation mode's plot and ranges): the angle of the first direction, so
// the sagittal one, and the ISB shoulder's elevation; 0 when the joint has no direction.
int primaryAngle(const JointPreset& preset);
// By slug or name, case-insensitive, '_', '-' and ' ' alike; nullopt when the joint has none.
std::optional<Direction> findDirection(const JointPreset& preset, std::string_view text);
std::string directionSlug(std::string_view name);  // "internal rotation" → "internal_rotation"

// The one reading of a direction (docs/readings.md): every table, list, export, history, grading
// and report takes it. `deg` is the end position from the zero in use (the neutral pose or the
// anatomical zero): how far the motion went into this direction, negative when it stopped that
// far short of the zero (a knee that never straightens to 0° reads extension −1.9°). `confined`
// marks where CN-2016 C.7 note (2) applies, as the standard has it: the shoulder, wrist, hip and
// ankle when the motion never reached this direction's side of neutral (the reading rounds below
// 0°), the elbow about its table's 90° zero; never the knee (its extension table holds the
// deficit) nor the neck and waist (C.7 does not grade them). The grading then counts the note's
// arc itself (the wrist between 10° and 50° of flexion: flexion reads 50°, graded at 40°).
struct DirectionReading {
  double deg = 0;
  bool confined = false;
};
// From the direction's angle's extent over a trial [min_deg, max_deg]: the positive direction
// reads max_deg, the negative one −min_deg; a direction read in a plane (the ISB shoulder's
// elevation) max(0, max_deg). No extent (min > max, not finite): 0.
DirectionReading directionReading(Joint joint, const Direction& direction, double min_deg,
                                  double max_deg);
// Whether note (2) applies to a reading of `direction_slug` of the joint (above).
bool readingConfined(Joint joint, std::string_view direction_slug, double reading_deg);
// A stored trial's reading: its rom_deg, except in exams saved before the reading was the end
// position (rom_deg then held the arc from the nearer extreme, or 0 and confined beyond it),
// whose reading comes back from the extent. The value needs no joint (bestTrial ranks by it).
double storedReadingDeg(const Measurement& m);
DirectionReading measurementReading(Joint joint, const Measurement& m);

}  // namespace romscope
