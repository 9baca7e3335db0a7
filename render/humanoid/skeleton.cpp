#include "render/humanoid/skeleton.h"

namespace romscope::render {
namespace {

struct Row {
  const char* name;
  const char* parent;
  double x, y, z;  // fractions of stature; x is the left side's (+X), mirrored for the right
  bool sided;
};

// Drillis & Contini heights (via Winter); lateral offsets are design estimates (the arm hangs 6°
// from the body, so that the continuous skin keeps a gap between hand and thigh). The forearm is
// vertical so that elbow, forearm_twist and wrist are collinear on a model-Z axis: half of the
// axial rotation can then move to forearm_twist without changing the wrist (pose.cpp).
constexpr Row kMidline[] = {
    {"origin", nullptr, 0, 0, 0, false},        {"pelvis", "origin", 0, 0, 0.53, false},
    {"lumbar", "pelvis", 0, 0.01, 0.60, false}, {"thorax", "lumbar", 0, 0, 0.70, false},
    {"neck", "thorax", 0, 0.01, 0.81, false},   {"head", "neck", 0, 0, 0.87, false},
    {"head_end", "head", 0, 0, 1.00, false},
};
constexpr Row kArm[] = {
    {"clavicle", "thorax", 0.02, 0, 0.80, true},
    {"shoulder", "clavicle", 0.115, 0, 0.81, true},
    {"elbow", "shoulder", 0.14, 0, 0.63, true},
    {"forearm_twist", "elbow", 0.14, 0, 0.5575, true},
    {"wrist", "forearm_twist", 0.14, 0, 0.485, true},
    {"hand_end", "wrist", 0.14, 0, 0.38, true},
};
constexpr Row kLeg[] = {
    {"hip", "pelvis", 0.05, 0, 0.53, true},         {"knee", "hip", 0.05, 0, 0.285, true},
    {"ankle", "knee", 0.05, 0, 0.04, true},         {"toes", "ankle", 0.05, -0.085, 0.012, true},
    {"toe_end", "toes", 0.05, -0.117, 0.012, true},
};

}  // namespace

int findHumanoidJoint(const std::vector<HumanoidJoint>& joints, std::string_view name) {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<HumanoidJoint> humanoidSkeleton(const HumanoidSpec& spec) {
  std::vector<HumanoidJoint> joints;
  const double h = spec.stature_m;
  auto add = [&](const Row& row, const char* suffix, double side) {
    HumanoidJoint j;
    j.name = std::string(row.name) + suffix;
    if (row.parent) {
      const std::string parent = std::string(row.parent);
      j.parent = findHumanoidJoint(joints, parent + suffix);
      if (j.parent < 0) j.parent = findHumanoidJoint(joints, parent);  // midline parent
    }
    j.position = glm::dvec3(side * row.x * h, row.y * h, row.z * h);
    joints.push_back(j);
  };
  for (const Row& row : kMidline) add(row, "", 1.0);
  for (auto [suffix, side] : {std::pair{"_L", 1.0}, std::pair{"_R", -1.0}})
    for (const Row& row : kArm) add(row, suffix, side);
  for (auto [suffix, side] : {std::pair{"_L", 1.0}, std::pair{"_R", -1.0}})
    for (const Row& row : kLeg) add(row, suffix, side);
  return joints;
}

}  // namespace romscope::render
