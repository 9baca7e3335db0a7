#include "core/joints/catalogue.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/joints/vocabulary.h"

namespace romscope {
namespace {

constexpr const char* kAaos = "AAOS via Norkin & White Table A.1";
constexpr const char* kAaosUnconfirmed =
    "AAOS (value from memory, unconfirmed; docs/clinical-rom.md §2)";
constexpr const char* kCnPractice = "CN forensic practice (SF/T 0111-2021 A.6 via CALC)";

// One motion about one ISB axis, before it is placed in a sequence.
struct AxisMotion {
  const char* name;
  const char* positive;
  const char* negative;
  double sign;  // +1: the right-hand rotation about the ISB axis is the positive motion
  double normal_positive;
  double normal_negative;
  const char* source;
};

// Per joint: the motion about ISB X (anterior), Y (superior) and Z (right), right side.
struct JointAxes {
  Joint joint;
  const char* proximal;
  const char* distal;
  AxisMotion x, y, z;
};

// Signs follow from the ISB axes (X anterior, Y superior, Z right): +Z swings a segment's
// downward long axis anteriorly (hip, elbow, wrist flexion; knee, neck and trunk flexion are the
// opposite), +X swings it medially (adduction, varus, ulnar deviation) and +Y turns the anterior
// face medially (internal rotation, pronation).
const JointAxes kJoints[] = {
    {Joint::Neck,
     "thorax",
     "head",
     {"lateral flexion", "right lateral flexion", "left lateral flexion", 1, 45, 45,
      kAaosUnconfirmed},
     {"rotation", "right rotation", "left rotation", -1, 60, 60, kAaosUnconfirmed},
     {"flexion/extension", "flexion", "extension", -1, 45, 45, kAaosUnconfirmed}},
    {Joint::Waist,
     "pelvis",
     "thorax",
     {"lateral flexion", "right lateral flexion", "left lateral flexion", 1, 30, 30, kCnPractice},
     {"rotation", "right rotation", "left rotation", -1, 30, 30, kCnPractice},
     {"flexion/extension", "flexion", "extension", -1, 90, 30, kCnPractice}},
    {Joint::Shoulder,
     "thorax",
     "humerus",
     {"adduction/abduction", "adduction", "abduction", 1, 45, 180, kAaos},
     {"internal/external rotation", "internal rotation", "external rotation", 1, 70, 90, kAaos},
     {"flexion/extension", "flexion", "extension", 1, 180, 60, kAaos}},
    {Joint::Elbow,
     "humerus",
     "forearm",
     {"carrying angle", "varus", "valgus", 1, 0, 0, "no clinical norm"},
     {"pronation/supination", "pronation", "supination", 1, 80, 80, kAaos},
     {"flexion/extension", "flexion", "extension", 1, 150, 0, kAaos}},
    {Joint::Wrist,
     "forearm",
     "hand",
     {"ulnar/radial deviation", "ulnar deviation", "radial deviation", 1, 30, 20, kAaos},
     {"axial rotation", "pronation", "supination", 1, 0, 0, "no clinical norm"},
     {"flexion/extension", "flexion", "extension", 1, 80, 70, kAaos}},
    {Joint::Hip,
     "pelvis",
     "femur",
     {"adduction/abduction", "adduction", "abduction", 1, 30, 45, kAaosUnconfirmed},
     {"internal/external rotation", "internal rotation", "external rotation", 1, 45, 45,
      kAaosUnconfirmed},
     {"flexion/extension", "flexion", "extension", 1, 120, 30,
      "AAOS (physio-pedia); extension unconfirmed"}},
    {Joint::Knee,
     "femur",
     "tibia",
     {"varus/valgus", "varus", "valgus", 1, 0, 0, "not graded clinically"},
     {"internal/external rotation", "internal rotation", "external rotation", 1, 0, 0,
      "not graded clinically"},
     {"flexion/extension", "flexion", "extension", -1, 135, 0, "AAOS (goniometer.io)"}},
    {Joint::Ankle,
     "tibia",
     "foot",
     {"inversion/eversion", "inversion", "eversion", 1, 35, 15, kAaosUnconfirmed},
     {"internal/external rotation", "internal rotation", "external rotation", 1, 0, 0,
      "not graded clinically"},
     {"dorsiflexion/plantarflexion", "dorsiflexion", "plantarflexion", 1, 20, 50,
      kAaosUnconfirmed}},
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string columnName(std::string_view positive, std::string_view negative) {
  std::string col;
  for (std::string_view part : {positive, std::string_view("_"), negative}) col += part;
  for (char& c : col)
    if (c == ' ' || c == '/') c = '_';
  return col + "_deg";
}

ClinicalAngle fromAxis(Joint joint, const AxisMotion& m, int raw_index) {
  ClinicalAngle a;
  a.name = m.name;
  a.positive = m.positive;
  a.negative = m.negative;
  a.name_zh = axisLabel(joint, m.name, Language::Chinese);
  a.column = columnName(m.positive, m.negative);
  a.coefficient[static_cast<std::size_t>(raw_index)] = m.sign;
  a.normal = {m.normal_positive, m.normal_negative, m.source};
  return a;
}

const AxisMotion& motionAbout(const JointAxes& j, int axis) {
  return axis == 0 ? j.x : axis == 1 ? j.y : j.z;
}

double wrap180(double deg) {
  double w = std::fmod(deg + 180.0, 360.0);
  if (w <= 0) w += 360.0;
  return w - 180.0;
}

}  // namespace

std::optional<Joint> parseJoint(std::string_view text) {
  const std::string t = lower(text);
  for (Joint j : allJoints())
    if (t == jointName(j)) return j;
  if (t == "cervical" || t == "cervical spine") return Joint::Neck;
  if (t == "trunk" || t == "lumbar" || t == "spine") return Joint::Waist;
  return std::nullopt;
}

std::optional<Side> parseSide(std::string_view text) {
  const std::string t = lower(text);
  if (t == "right" || t == "r") return Side::Right;
  if (t == "left" || t == "l") return Side::Left;
  return std::nullopt;
}

std::optional<AngleMode> parseAngleMode(std::string_view text) {
  const std::string t = lower(text);
  if (t == "isb") return AngleMode::Isb;
  if (t == "paper") return AngleMode::Paper;
  return std::nullopt;
}

std::string_view jointName(Joint joint) {
  static constexpr std::string_view names[] = {"neck",  "waist", "shoulder", "elbow",
                                               "wrist", "hip",   "knee",     "ankle"};
  return names[static_cast<int>(joint)];
}

std::string_view sideName(Side side) {
  return side == Side::Right ? "right" : "left";
}

const std::array<Joint, 8>& allJoints() {
  static const std::array<Joint, 8> all = {Joint::Neck,  Joint::Waist, Joint::Shoulder,
                                           Joint::Elbow, Joint::Wrist, Joint::Hip,
                                           Joint::Knee,  Joint::Ankle};
  return all;
}

JointPreset jointPreset(Joint joint, Side side, AngleMode mode) {
  const JointAxes& axes = *std::find_if(std::begin(kJoints), std::end(kJoints),
                                        [&](const JointAxes& j) { return j.joint == joint; });
  JointPreset p;
  p.joint = joint;
  p.side = side;
  p.mode = mode;
  p.proximal_segment = axes.proximal;
  p.distal_segment = axes.distal;
  const bool axial = joint == Joint::Neck || joint == Joint::Waist;
  // neck and waist are midline: no mirroring, "left"/"right" only name the directions
  p.mirror = side == Side::Left && !axial;
  p.name = axial ? std::string(jointName(joint))
                 : std::string(sideName(side)) + " " + std::string(jointName(joint));

  if (mode == AngleMode::Paper) {
    // seed paper: single carrier, Z-Y-X = flexion, axial rotation, ab/adduction
    p.sequence = *parseEulerSequence("ZYX");
    for (int k = 0; k < 3; ++k)
      p.angles[static_cast<std::size_t>(k)] =
          fromAxis(joint, motionAbout(axes, p.sequence.axes[static_cast<std::size_t>(k)]), k);
    return p;
  }
  if (joint == Joint::Shoulder) {
    // ISB humerothoracic Y-X'-Y'' (Wu 2005): plane of elevation, elevation, axial rotation.
    // Raw a1 = −90° is the flexion plane, ±180° the abduction plane; with no twist a3 = −a1, so
    // the axial rotation is a1 + a3.
    p.sequence = *parseEulerSequence("YXY");
    ClinicalAngle plane{"plane of elevation",
                        "toward flexion plane",
                        "behind abduction plane",
                        axisLabel(joint, "plane of elevation", Language::Chinese),
                        "plane_of_elevation_deg",
                        {1, 0, 0},
                        180.0,
                        {90, 0, "0° = abduction plane, 90° = flexion plane (Wu 2005)"}};
    ClinicalAngle elevation{
        "elevation",     "elevation", "", axisLabel(joint, "elevation", Language::Chinese),
        "elevation_deg", {0, 1, 0},   0,  {180, 0, kAaos}};
    ClinicalAngle rotation = fromAxis(joint, axes.y, 0);
    rotation.coefficient = {1, 0, 1};
    p.angles = {plane, elevation, rotation};
    p.note =
        "ISB Y-X-Y is singular with the arm at the side (the neutral pose): plane of "
        "elevation and axial rotation are undefined until the arm is raised; use --sequence "
        "XZY or paper mode for single-plane tests.";
    return p;
  }
  // ISB/JCS Z-X'-Y'': flexion about the proximal Z, ab/adduction about the floating axis,
  // axial rotation about the distal Y.
  p.sequence = *parseEulerSequence("ZXY");
  for (int k = 0; k < 3; ++k)
    p.angles[static_cast<std::size_t>(k)] =
        fromAxis(joint, motionAbout(axes, p.sequence.axes[static_cast<std::size_t>(k)]), k);
  return p;
}

Eigen::Matrix3d presetRotation(const JointPreset& preset, const Eigen::Matrix3d& R) {
  if (!preset.mirror) return R;
  const Eigen::Matrix3d M = Eigen::Vector3d(1, 1, -1).asDiagonal();
  return M * R * M;
}

Eigen::Vector3d clinicalAngles(const JointPreset& preset, const Eigen::Vector3d& raw) {
  Eigen::Vector3d out;
  for (std::size_t k = 0; k < 3; ++k) {
    const ClinicalAngle& a = preset.angles[k];
    const double v = a.coefficient[0] * raw[0] + a.coefficient[1] * raw[1] +
                     a.coefficient[2] * raw[2] + a.offset_deg;
    out[static_cast<Eigen::Index>(k)] = wrap180(v);
  }
  return out;
}

double percentOfNormal(const ClinicalAngle& angle, double value) {
  const double normal = value >= 0 ? angle.normal.positive_deg : angle.normal.negative_deg;
  if (!(normal > 0)) return std::nan("");
  return 100.0 * std::abs(value) / normal;
}

}  // namespace romscope
