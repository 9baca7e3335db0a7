#include "render/gl/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace romscope::render {
namespace {

constexpr float kDegreesPerPixel = 0.3f;
constexpr float kMaxPitchDeg = 85.0f;  // keeps the up vector away from the view direction
constexpr float kMinDistance = 0.3f;
constexpr float kMaxDistance = 20.0f;

}  // namespace

void OrbitCamera::orbit(float dx_pixels, float dy_pixels) {
  yaw_deg = std::remainder(yaw_deg - dx_pixels * kDegreesPerPixel, 360.0f);
  pitch_deg = std::clamp(pitch_deg + dy_pixels * kDegreesPerPixel, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), kMinDistance, kMaxDistance);
}

glm::vec3 OrbitCamera::eye() const {
  const float yaw = glm::radians(yaw_deg);
  const float pitch = glm::radians(std::clamp(pitch_deg, -kMaxPitchDeg, kMaxPitchDeg));
  return target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                       std::cos(pitch) * std::cos(yaw));
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, glm::vec3(0, 1, 0));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float safe_aspect = aspect > 0.0f ? aspect : 1.0f;
  return glm::perspective(glm::radians(fov_y_deg), safe_aspect, near_plane, far_plane);
}

}  // namespace romscope::render
