#pragma once
// The joint catalogue: for each joint and side, the Euler sequence, the clinical name and sign of
// each angle, left-side mirroring, the segments (carriers) it needs and the normal ranges with
// their source (docs/clinical-rom.md §2–§3).
//
// Axes are ISB's: X anterior, Y superior (along the segment), Z to the right. Carriers are assumed
// mounted with their frame (docs/architecture.md §5.2) aligned to the segment's ISB axes; the
// joint rotation is taken in that frame. The left side is mirrored in the sagittal plane
// (R → M·R·M, M = diag(1, 1, −1), Wu 2005) so that the same clinical motion has the same sign on
// both sides.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/euler.h"

namespace romscope {

enum class Joint { Neck, Waist, Shoulder, Elbow, Wrist, Hip, Knee, Ankle };
enum class Side { Right, Left };
// Isb: the ISB/JCS sequence of the joint (two-carrier biomechanics). Paper: the seed paper's
// single-carrier Z-Y-X (flexion, axial rotation, ab/adduction).
enum class AngleMode { Isb, Paper };

struct NormalRange {
  double positive_deg = 0;  // normal maximum in the positive direction (≥ 0)
  double negative_deg = 0;  // normal maximum in the negative direction (≥ 0)
  std::string source;       // where the numbers come from
};

// One clinical angle: value = wrap180(Σ coefficient[k]·a_k + offset_deg) of the raw Euler angles.
struct ClinicalAngle {
  std::string name;      // "flexion/extension"
  std::string positive;  // motion reported as positive, e.g. "flexion"
  std::string negative;  // motion reported as negative, e.g. "extension"
  std::string name_zh;   // 简体中文 from core/joints/vocabulary.h, e.g. "屈曲/伸展"
  std::string column;    // CSV column, e.g. "flexion_extension_deg"
  std::array<double, 3> coefficient{0, 0, 0};
  double offset_deg = 0;
  NormalRange normal;
};

struct JointPreset {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  AngleMode mode = AngleMode::Isb;
  std::string name;        // "right elbow"
  EulerSequence sequence;  // sequence of the raw angles a1, a2, a3
  std::array<ClinicalAngle, 3> angles;
  std::string proximal_segment;  // e.g. "humerus" (two-carrier mode)
  std::string distal_segment;    // e.g. "forearm"
  bool mirror = false;           // left limb: mirror the rotation before decomposing
  std::string note;              // caveat shown to the user (e.g. shoulder singularity)
};

std::optional<Joint> parseJoint(std::string_view text);          // "elbow", "Knee", …
std::optional<Side> parseSide(std::string_view text);            // "left"/"l", "right"/"r"
std::optional<AngleMode> parseAngleMode(std::string_view text);  // "isb", "paper"
std::string_view jointName(Joint joint);
std::string_view sideName(Side side);
constexpr Side otherSide(Side side) {
  return side == Side::Right ? Side::Left : Side::Right;
}
const std::array<Joint, 8>& allJoints();

JointPreset jointPreset(Joint joint, Side side, AngleMode mode = AngleMode::Isb);

// The rotation that is decomposed: R itself, or M·R·M for a mirrored (left) preset.
Eigen::Matrix3d presetRotation(const JointPreset& preset, const Eigen::Matrix3d& joint_rotation);
// Clinical values (deg) from the raw Euler angles (deg) of presetRotation().
Eigen::Vector3d clinicalAngles(const JointPreset& preset, const Eigen::Vector3d& raw_deg);
// Percentage of the normal range reached by a value (positive or negative direction).
double percentOfNormal(const ClinicalAngle& angle, double value_deg);

}  // namespace romscope
