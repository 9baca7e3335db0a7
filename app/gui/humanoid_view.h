#pragma once
// The humanoid in the centre of the window: the measured rotation drives the examined joint
// through the joint preset's axis mapping (every other joint holds neutral), with a ghost of the
// neutral pose, an arc of the ROM reached and an axes gizmo on the moving segment.
#include <array>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/gimbal.h"
#include "render/gl/line_renderer.h"
#include "render/gl/orbit_camera.h"
#include "render/humanoid/pose.h"
#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {
class HumanoidScene;
struct SceneInput;
}  // namespace romscope::render

namespace romscope::app {

class ExamSession;
struct PanelState;

// Finds assets/humanoid.md5mesh: $ROMSCOPE_ASSETS, then next to the executable's build tree,
// then the source tree the binary was built from. Empty when none exists.
std::string findHumanoidAsset();

class HumanoidView {
 public:
  explicit HumanoidView(const std::string& md5_path);  // throws std::runtime_error naming it
  ~HumanoidView();

  void update(const ExamSession& session, const PanelState& ui);
  // Viewport in window pixels with a top-left origin; framebuffer_h converts to GL's. The top
  // hidden_top rows lie behind an overlay (presentation mode's angle strip): the camera frames
  // the joint in the rows below and the figure goes on behind the overlay. cleared: the caller
  // cleared the viewport to background() already.
  void draw(int x, int y, int w, int h, int framebuffer_h, int hidden_top = 0,
            bool cleared = false);
  glm::vec4 background() const;  // the view's clear colour (black in presentation mode)
  // Where the last draw put the figure, its ghost, the arcs and the gizmo: GL pixels (x, y, w,
  // h, origin bottom-left) inside the viewport; the FXAA pass covers only this (the rest of the
  // view is the background and the floor grid).
  std::array<int, 4> contentRect() const { return content_rect_; }
  render::OrbitCamera& camera();
  // The camera frames the examined joint's two segments over their normal range (fill of the
  // view's height) on the next draw, from the current yaw and pitch.
  void frameJoint() { fit_pending_ = true; }
  void lookFrom(render::ClinicalView view);  // then frames the joint
  void wholeBody();                          // the standing figure, three-quarter front
  bool turntable = false;                    // the camera turns kTurntableDegPerS about the body
  bool close_up = false;         // the camera follows the moving segment and what it carries, close
  void advance(double seconds);  // the turntable's time
  // render::SceneInput::mark_drawn: the scene marks in the stencil what it draws (FXAA's mode)
  bool mark_drawn = false;
  // GL world points the camera frames: the two segments' joints at neutral and at both ends of
  // the primary angle's normal range
  const std::vector<glm::vec3>& framingPoints() const { return framing_points_; }
  // the same joints in the current pose (GL world)
  std::vector<glm::vec3> segmentPoints() const;
  float lastAspect() const { return last_aspect_; }
  // the teaching sequence's gimbal rings of the current rotation; nullopt when not shown
  const std::optional<GimbalRings>& gimbal() const { return gimbal_; }
  bool present = false;      // presentation mode: the arc and the normal range always drawn
  bool show_gimbal = false;  // the Teaching panel's first sequence as gimbal rings on the joint

  const render::SkinnedMesh& mesh() const { return mesh_; }
  // The landmark the Calibration panel has armed, on the posed figure (MD5 space); nullopt when
  // none is armed.
  const std::optional<glm::vec3>& landmark() const { return landmark_; }
  const std::vector<glm::mat4>& palette() const { return palette_; }
  // the same pose skinned on the GPU (transform feedback) and on the CPU, ms per pass
  double gpuSkinningMs(int repeats);
  double cpuSkinningMs(int repeats);

 private:
  void configureFor(const ExamSession& session);
  void collectFramingPoints(const JointPreset& preset);
  void addGimbal(const glm::vec3& centre);
  std::optional<render::RomArc> normalRangeArc(const render::RomArc& reached) const;
  bool arcAxis(const JointPreset& preset, Eigen::Vector3d clinical);
  std::vector<glm::vec3> closeUpPoints() const;

  render::SkinnedMesh mesh_;
  std::unique_ptr<render::HumanoidScene> scene_;
  render::SkeletonPose pose_;
  std::vector<glm::mat4> palette_, neutral_palette_, globals_;
  std::vector<glm::vec3> cpu_positions_, cpu_normals_;
  // for the current joint
  int configured_joint_ = -1, configured_side_ = -1;
  int driven_ = -1, child_ = -1, highlight_part_ = -1;
  glm::vec3 arc_axis_local_{1, 0, 0};  // the primary angle's rotation axis, parent frame
  int primary_ = 0;                    // the preset's primary angle (core/exam/direction.h)
  bool show_ghost_ = true, show_gizmo_ = true, show_arc_ = true;
  double arc_min_ = 0, arc_max_ = 0;
  bool arc_valid_ = false;
  std::optional<glm::vec3> landmark_;
  std::vector<int> segment_joints_;  // the proximal segment's root, the joint, the distal chain
  std::vector<glm::vec3> framing_points_;
  std::optional<GimbalRings> gimbal_;
  render::LineBatch gimbal_batch_;
  std::vector<glm::mat4> neutral_globals_;
  double normal_positive_deg_ = 0, normal_negative_deg_ = 0;
  std::array<int, 4> contentRect(const glm::mat4& projection, const glm::mat4& clip_from_md5, int x,
                                 int y, int w, int h, const render::SceneInput& in) const;
  std::array<int, 4> content_rect_{0, 0, 0, 0};
  bool fit_pending_ = true;
  float last_aspect_ = 0.0f;
};

// Of the view's height, what the framed segments span: most of the view, with room for the
// skin's thickness around the joints.
inline constexpr float kJointFill = 0.78f;
// The close-up: the moving segment and what it carries, with room for the skin around them.
inline constexpr float kCloseUpFill = 0.72f;
// m: the least a close-up frames, so that the proximal segment shows and with it the angle
inline constexpr float kCloseUpMinSpanM = 0.26f;

}  // namespace romscope::app
