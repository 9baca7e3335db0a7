#include "render/humanoid/landmark_anchor.h"

#include "core/joints/landmark.h"

namespace romscope::render {
namespace {

// The right side's landmarks (x < 0) and the midline ones, on the 1.75 m humanoid of
// body_plan.cpp: the surface of its limbs at the bony points (epicondyles at the knee and elbow
// spheres' sides, malleoli beside the ankle, the styloids at the wrist, …). The left side is the
// mirror image. Limb joints get the landmark's side ("hip" → "hip_R"); the pelvis and the head
// carry both sides' landmarks.
struct Row {
  std::string_view abbreviation;
  std::string_view joint;  // base name; sided when the landmark is bilateral
  glm::vec3 right;
};
constexpr Row kRows[] = {
    {"ASIS", "pelvis", {-0.120f, -0.100f, 0.980f}},
    {"PSIS", "pelvis", {-0.045f, 0.100f, 1.000f}},
    {"SACRUM", "pelvis", {0.000f, 0.110f, 0.970f}},
    {"HJC", "hip", {-0.0875f, 0.000f, 0.9275f}},
    {"LE", "hip", {-0.140f, 0.000f, 0.510f}},
    {"ME", "hip", {-0.035f, 0.000f, 0.510f}},
    {"LC", "knee", {-0.135f, 0.000f, 0.470f}},
    {"MC", "knee", {-0.040f, 0.000f, 0.470f}},
    {"LM", "knee", {-0.120f, 0.005f, 0.070f}},
    {"MM", "knee", {-0.056f, -0.005f, 0.075f}},
    {"CAL", "ankle", {-0.0875f, 0.050f, 0.030f}},
    {"MH1", "ankle", {-0.045f, -0.150f, 0.030f}},
    {"MH5", "ankle", {-0.130f, -0.130f, 0.030f}},
    {"IJ", "thorax", {0.000f, -0.090f, 1.400f}},
    {"PX", "thorax", {0.000f, -0.110f, 1.220f}},
    {"C7", "thorax", {0.000f, 0.070f, 1.430f}},
    {"T8", "thorax", {0.000f, 0.115f, 1.250f}},
    {"GH", "shoulder", {-0.20125f, 0.000f, 1.4175f}},
    {"EL", "shoulder", {-0.279f, 0.000f, 1.1025f}},
    {"EM", "shoulder", {-0.211f, 0.000f, 1.1025f}},
    {"RS", "forearm_twist", {-0.273f, 0.000f, 0.855f}},
    {"US", "forearm_twist", {-0.217f, 0.000f, 0.855f}},
    {"MCP2", "wrist", {-0.271f, 0.000f, 0.760f}},
    {"MCP5", "wrist", {-0.218f, 0.000f, 0.760f}},
    {"TRAG", "head", {-0.080f, 0.000f, 1.640f}},
    {"IO", "head", {-0.035f, -0.095f, 1.660f}},
};

}  // namespace

std::optional<LandmarkAnchor> landmarkAnchor(std::string_view key) {
  const std::optional<LandmarkKey> parsed = parseLandmarkKey(key);
  if (!parsed) return std::nullopt;
  for (const Row& row : kRows) {
    if (row.abbreviation != parsed->info->abbreviation) continue;
    LandmarkAnchor a{std::string(row.joint), row.right};
    if (parsed->side) {
      const bool left = *parsed->side == Side::Left;
      const bool midline_joint = row.joint == "pelvis" || row.joint == "head";
      if (!midline_joint) a.joint += left ? "_L" : "_R";
      if (left) a.bind_point.x = -a.bind_point.x;
    }
    return a;
  }
  return std::nullopt;
}

std::optional<glm::vec3> posedLandmark(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
                                       std::string_view key) {
  const std::optional<LandmarkAnchor> a = landmarkAnchor(key);
  if (!a) return std::nullopt;
  const int j = mesh.jointIndex(a->joint);
  if (j < 0 || static_cast<std::size_t>(j) >= palette.size()) return std::nullopt;
  return glm::vec3(palette[static_cast<std::size_t>(j)] * glm::vec4(a->bind_point, 1.0f));
}

}  // namespace romscope::render
