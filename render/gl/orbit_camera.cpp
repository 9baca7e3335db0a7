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

void OrbitCamera::turn(float seconds) {
  yaw_deg = std::remainder(yaw_deg + seconds * kTurntableDegPerS, 360.0f);
}

void OrbitCamera::lookFrom(ClinicalView view, bool from_left) {
  switch (view) {
    case ClinicalView::Sagittal:  // the character's right is −X in GL world: yaw −90° sees it
      yaw_deg = from_left ? 90.0f : -90.0f;
      pitch_deg = 0.0f;
      break;
    case ClinicalView::Frontal:
      yaw_deg = 0.0f;
      pitch_deg = 0.0f;
      break;
    case ClinicalView::Transverse:  // from above, the front at the bottom of the picture
      yaw_deg = 0.0f;
      pitch_deg = kMaxPitchDeg;
      break;
  }
}

ScreenSpan screenSpan(const OrbitCamera& camera, std::span<const glm::vec3> points, float aspect) {
  const glm::mat4 clip = camera.projection(aspect) * camera.view();
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : points) {
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    if (c.w <= camera.near_plane) return {10.0f, 10.0f, glm::vec2(0.0f)};
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  if (points.empty()) return {};
  return {0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y), 0.5f * (lo + hi)};
}

void OrbitCamera::fit(std::span<const glm::vec3> points, float aspect, float fill) {
  if (points.empty() || fill <= 0.0f) return;
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  target = 0.5f * (lo + hi);
  // the span shrinks as the camera backs off: bisect the distance, then centre the picture by
  // moving the target across the view, twice (centring changes the perspective a little)
  for (int pass = 0; pass < 3; ++pass) {
    float near_d = kMinDistance, far_d = kMaxDistance;
    for (int i = 0; i < 40; ++i) {
      distance = 0.5f * (near_d + far_d);
      const ScreenSpan s = screenSpan(*this, points, aspect);
      (std::max(s.width, s.height) > fill ? near_d : far_d) = distance;
    }
    distance = far_d;
    const ScreenSpan s = screenSpan(*this, points, aspect);
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    const float half_h = distance * std::tan(glm::radians(fov_y_deg) * 0.5f);
    target += right * (s.centre.x * half_h * aspect) + up * (s.centre.y * half_h);
  }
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
