#include "app/gui/humanoid_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "app/gui/panels.h"
#include "app/session/exam_session.h"
#include "core/geometry/euler.h"
#include "render/gl/frames.h"
#include "render/gl/humanoid_scene.h"
#include "render/humanoid/cpu_skinning.h"
#include "render/humanoid/landmark_anchor.h"
#include "render/humanoid/md5_generator.h"
#include "render/humanoid/md5_load.h"

namespace romscope::app {
namespace {

namespace fs = std::filesystem;

std::string partFor(Joint joint, Side side) {
  const std::string s = side == Side::Left ? "_L" : "_R";
  switch (joint) {
    case Joint::Neck:
      return "head";
    case Joint::Waist:
      return "thorax";
    case Joint::Shoulder:
      return "upperarm" + s;
    case Joint::Elbow:
      return "forearm" + s;
    case Joint::Wrist:
      return "hand" + s;
    case Joint::Hip:
      return "thigh" + s;
    case Joint::Knee:
      return "shank" + s;
    case Joint::Ankle:
      return "foot" + s;
  }
  return "";
}

// The rotation axis (unit) and angle of a rotation matrix.
glm::vec3 rotationAxis(const glm::mat3& r) {
  const glm::vec3 v(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);
  const float n = glm::length(v);
  return n > 1e-6f ? v / n : glm::vec3(1, 0, 0);
}

}  // namespace

std::string findHumanoidAsset() {
  std::error_code ec;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("ROMSCOPE_ASSETS"))
    candidates.emplace_back(fs::path(env) / "humanoid.md5mesh");
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() /
                         "../../../assets/humanoid.md5mesh");  // build/<preset>/app
    candidates.push_back(exe.parent_path() / "../share/romscope/humanoid.md5mesh");  // installed
  }
#ifdef ROMSCOPE_SOURCE_ASSETS_DIR
  candidates.emplace_back(fs::path(ROMSCOPE_SOURCE_ASSETS_DIR) / "humanoid.md5mesh");
#endif
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return fs::weakly_canonical(c, ec).string();
  return "";
}

HumanoidView::HumanoidView(const std::string& md5_path)
    : mesh_(md5_path.empty() ? render::loadSkinnedMeshFromMemory(render::generateHumanoidMd5(),
                                                                 "generated humanoid")
                             : render::loadSkinnedMesh(md5_path)),
      scene_(std::make_unique<render::HumanoidScene>(mesh_)) {
  pose_ = render::bindPose(mesh_);
  neutral_palette_ = render::skinningPalette(mesh_, pose_);
  palette_ = neutral_palette_;
  globals_ = render::jointGlobals(mesh_, pose_);
}

HumanoidView::~HumanoidView() = default;

render::OrbitCamera& HumanoidView::camera() {
  return scene_->camera();
}

void HumanoidView::configureFor(const ExamSession& session) {
  const JointPreset& preset = session.isbPreset();
  configured_joint_ = static_cast<int>(preset.joint);
  configured_side_ = static_cast<int>(preset.side);
  driven_ = render::drivenJoint(mesh_, preset.joint, preset.side);
  highlight_part_ = -1;
  const std::string part = partFor(preset.joint, preset.side);
  for (std::size_t i = 0; i < mesh_.parts.size(); ++i)
    if (mesh_.parts[i] == part) highlight_part_ = static_cast<int>(i);
  // the segment the joint moves: its first child that is not a twist helper
  child_ = -1;
  for (std::size_t j = 0; j < mesh_.joints.size(); ++j)
    if (mesh_.joints[j].parent == driven_ &&
        mesh_.joints[j].name.find("twist") == std::string::npos) {
      child_ = static_cast<int>(j);
      break;
    }
  if (child_ < 0)
    for (std::size_t j = 0; j < mesh_.joints.size(); ++j)
      if (mesh_.joints[j].parent == driven_) child_ = static_cast<int>(j);
  // look at the examined joint from its side, where its primary (sagittal) motion shows
  if (driven_ >= 0) {
    render::OrbitCamera& cam = scene_->camera();
    cam = render::OrbitCamera{};
    const glm::vec3 p = mesh_.joints[static_cast<std::size_t>(driven_)].bind_position;
    const bool axial = preset.joint == Joint::Neck || preset.joint == Joint::Waist;
    cam.yaw_deg = axial ? -50.0f : (preset.side == Side::Left ? 62.0f : -62.0f);
    cam.target = glm::vec3(p.x * 0.5f, 0.9f, 0.0f);  // the whole figure, the joint in view
    cam.distance = 3.5f;
  }
  // the primary (first clinical) angle's axis: pose +10° of it alone and read the rotation back
  arc_valid_ = false;
  if (driven_ < 0) return;
  if (const auto raw = render::rawFromClinical(preset, Eigen::Vector3d(10, 0, 0))) {
    render::SkeletonPose p = render::bindPose(mesh_);
    render::applyJointAngles(mesh_, preset, *raw, &p);
    const glm::mat3 r = p.local_rotation[static_cast<std::size_t>(driven_)];
    arc_axis_local_ = rotationAxis(r);
    arc_valid_ = child_ >= 0;
  }
}

void HumanoidView::update(const ExamSession& session, const PanelState& ui) {
  const JointPreset& preset = session.isbPreset();
  if (configured_joint_ != static_cast<int>(preset.joint) ||
      configured_side_ != static_cast<int>(preset.side))
    configureFor(session);
  show_ghost_ = ui.teaching.show_ghost;
  show_gizmo_ = ui.teaching.show_gizmo;
  show_arc_ = ui.teaching.show_arc;
  pose_ = render::bindPose(mesh_);
  if (const auto& r = session.jointRotation()) {
    const Eigen::Vector3d raw = decomposeEuler(presetRotation(preset, *r), preset.sequence).deg();
    render::applyJointAngles(mesh_, preset, raw, &pose_);
  }
  palette_ = render::skinningPalette(mesh_, pose_);
  // the joints' transforms from the palette (what jointGlobals() does), not a second walk
  globals_.resize(palette_.size());
  for (std::size_t j = 0; j < palette_.size(); ++j)
    globals_[j] = palette_[j] * mesh_.joints[j].bind_global;
  // the arc shows the primary angle's ROM, in the ISB clinical sense of the preset
  const auto& e = session.rom().extents()[0];
  const ClinicalAngle* shown = session.clinical(0);
  arc_min_ = e.empty() ? 0 : e.min_deg;
  arc_max_ = e.empty() ? 0 : e.max_deg;
  // the ROM table may be in another sequence than the ISB preset: the arc is drawn only when the
  // first shown angle is the preset's first clinical angle
  if (!shown || shown->name != preset.angles[0].name) arc_min_ = arc_max_ = 0;
  landmark_.reset();
  if (const LiveCalibration* live = session.workflow().live(); live && live->armed())
    landmark_ = render::posedLandmark(mesh_, palette_, *live->armed());
}

void HumanoidView::draw(int x, int y, int w, int h, int framebuffer_h) {
  render::SceneInput in;
  in.palette = palette_;
  if (show_ghost_) in.neutral_palette = neutral_palette_;
  in.highlighted_part = highlight_part_;
  in.landmark = landmark_;
  in.show.ghost = show_ghost_;
  in.show.gizmo = show_gizmo_ && driven_ >= 0;
  in.show.arc = show_arc_ && arc_valid_ && arc_max_ > arc_min_;
  if (driven_ >= 0) {
    const glm::mat4& g = globals_[static_cast<std::size_t>(driven_)];
    in.gizmo = render::isbGizmoFrame(g);
    if (in.show.arc) {
      const int parent = mesh_.joints[static_cast<std::size_t>(driven_)].parent;
      const glm::mat3 parent_rot =
          parent >= 0 ? glm::mat3(globals_[static_cast<std::size_t>(parent)]) : glm::mat3(1.0f);
      const glm::mat4& bind = mesh_.joints[static_cast<std::size_t>(driven_)].bind_global;
      const glm::vec3 centre = glm::vec3(g[3]);
      const glm::vec3 child_bind = mesh_.joints[static_cast<std::size_t>(child_)].bind_position;
      render::RomArc arc;
      arc.centre = centre;
      arc.axis = parent_rot * arc_axis_local_;
      arc.start_direction = parent_rot * (child_bind - glm::vec3(bind[3]));
      arc.radius = 0.8f * glm::length(child_bind - glm::vec3(bind[3]));
      arc.min_deg = static_cast<float>(arc_min_);
      arc.max_deg = static_cast<float>(arc_max_);
      in.arc = arc;
    }
  }
  scene_->draw(in, x, framebuffer_h - (y + h), w, h);
}

double HumanoidView::gpuSkinningMs(int repeats) {
  return scene_->meshRenderer().timeGpuSkinningMs(palette_, repeats);
}

double HumanoidView::cpuSkinningMs(int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i)
    render::skinCpu(mesh_, palette_, &cpu_positions_, &cpu_normals_);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count() / std::max(1, repeats);
}

}  // namespace romscope::app
