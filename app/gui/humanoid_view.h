#pragma once
// The humanoid in the centre of the window: the measured rotation drives the examined joint
// through the joint preset's axis mapping (every other joint holds neutral), with a ghost of the
// neutral pose, an arc of the ROM reached and an axes gizmo on the moving segment.
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/humanoid/pose.h"
#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {
class HumanoidScene;
struct OrbitCamera;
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
  // Viewport in window pixels with a top-left origin; framebuffer_h converts to GL's.
  void draw(int x, int y, int w, int h, int framebuffer_h);
  render::OrbitCamera& camera();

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

  render::SkinnedMesh mesh_;
  std::unique_ptr<render::HumanoidScene> scene_;
  render::SkeletonPose pose_;
  std::vector<glm::mat4> palette_, neutral_palette_, globals_;
  std::vector<glm::vec3> cpu_positions_, cpu_normals_;
  // for the current joint
  int configured_joint_ = -1, configured_side_ = -1;
  int driven_ = -1, child_ = -1, highlight_part_ = -1;
  glm::vec3 arc_axis_local_{1, 0, 0};  // the primary angle's rotation axis, parent frame
  bool show_ghost_ = true, show_gizmo_ = true, show_arc_ = true;
  double arc_min_ = 0, arc_max_ = 0;
  bool arc_valid_ = false;
  std::optional<glm::vec3> landmark_;
};

}  // namespace romscope::app
