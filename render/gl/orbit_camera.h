#pragma once
// A turntable camera around a target point in GL world space (Y up; the humanoid faces +Z).
#include <glm/glm.hpp>

namespace romscope::render {

struct OrbitCamera {
  // Defaults frame a 1.75 m standing figure (feet at y = 0) in a three-quarter front view from
  // the character's right.
  float yaw_deg = -35.0f;  // about +Y; 0 looks at the character's front (camera on +Z)
  float pitch_deg = 8.0f;  // above the horizon, clamped to ±85°
  float distance = 3.6f;   // metres from target
  glm::vec3 target{0.0f, 0.9f, 0.0f};
  float fov_y_deg = 35.0f;
  float near_plane = 0.05f;
  float far_plane = 50.0f;

  void orbit(float dx_pixels, float dy_pixels);  // a mouse drag; 0.3° per pixel
  void zoom(float steps);                        // wheel steps; + moves closer, 10 % a step
  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;  // aspect = width / height
};

}  // namespace romscope::render
