#pragma once
// Where each anatomical landmark (core/joints/landmark.h: "LE_R", "IJ", …) lies on the romscope
// humanoid, so the Calibration panel can show the technician where to put the pointer: a point
// on the skin in the bind pose and the joint whose motion carries it (the bone it is on).
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

struct LandmarkAnchor {
  std::string joint;     // the MD5 joint that moves the landmark's bone: "hip_R" for LE_R
  glm::vec3 bind_point;  // MD5 model space (metres, x = the subject's left, −y = forward, z up)
};

// nullopt for a key that is not a landmark of core/joints/landmark.h.
std::optional<LandmarkAnchor> landmarkAnchor(std::string_view key);

// The landmark on the posed humanoid (palette from skinningPalette): nullopt when the key is
// unknown or the mesh lacks its joint.
std::optional<glm::vec3> posedLandmark(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
                                       std::string_view key);

}  // namespace romscope::render
