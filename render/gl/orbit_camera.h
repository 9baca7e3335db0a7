#pragma once
// A turntable camera around a target point in GL world space (Y up; the humanoid faces +Z).
#include <glm/glm.hpp>
#include <span>

namespace romscope::render {

// The clinical planes a teacher shows a motion in: each view looks along the plane's normal.
enum class ClinicalView {
  Sagittal,    // from the examined side (flexion/extension in the picture's plane)
  Frontal,     // from the front (abduction/adduction)
  Transverse,  // from above (rotation about the long axis)
};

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
  // The turntable: yaw advances kTurntableDegPerS per second of seconds.
  void turn(float seconds);
  // Yaw and pitch of a clinical view; from_left: the sagittal view from the subject's left.
  void lookFrom(ClinicalView view, bool from_left);
  // Keeps yaw and pitch; sets target and distance so the points (GL world) span `fill` of the
  // view's height, or of its width where they are wider than the view's aspect, centred.
  void fit(std::span<const glm::vec3> points, float aspect, float fill);
  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;  // aspect = width / height
};

inline constexpr float kTurntableDegPerS = 12.0f;  // one turn in 30 s: slow enough to follow

// The points' extent on screen as fractions of the view: x and y spans of their normalised
// device coordinates over 2 (1 = the whole view). Points behind the camera count as 10.
struct ScreenSpan {
  float width = 0.0f, height = 0.0f;
  glm::vec2 centre{0.0f};  // NDC of the spans' middle
};
ScreenSpan screenSpan(const OrbitCamera& camera, std::span<const glm::vec3> points, float aspect);

}  // namespace romscope::render
