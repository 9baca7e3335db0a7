#include "app/gui/humanoid_view.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "app/gui/panels.h"
#include "app/session/exam_session.h"
#include "core/exam/direction.h"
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

// The joints of the examined segments: the proximal segment's root (the driven joint's parent),
// the driven joint and two segments below it (twist helpers pass through).
std::vector<int> segmentJoints(const render::SkinnedMesh& mesh, int driven) {
  std::vector<int> chain;
  if (driven < 0) return chain;
  const int parent = mesh.joints[static_cast<std::size_t>(driven)].parent;
  if (parent >= 0) chain.push_back(parent);
  chain.push_back(driven);
  int at = driven;
  for (int steps = 0; steps < 2;) {
    int next = -1;
    for (std::size_t j = 0; j < mesh.joints.size() && next < 0; ++j)
      if (mesh.joints[j].parent == at) next = static_cast<int>(j);
    if (next < 0) break;
    chain.push_back(next);
    if (mesh.joints[static_cast<std::size_t>(next)].name.find("twist") == std::string::npos)
      ++steps;
    at = next;
  }
  return chain;
}

glm::vec3 toWorld(const glm::mat4& md5_global) {
  return glm::vec3(render::md5ToWorld() * md5_global[3]);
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
  neutral_globals_ = globals_;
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
  // look at the examined joint from its side, where its primary (sagittal) motion shows, close
  // enough that its segments fill the view
  collectFramingPoints(preset);
  if (driven_ >= 0) {
    render::OrbitCamera& cam = scene_->camera();
    cam = render::OrbitCamera{};
    const bool axial = preset.joint == Joint::Neck || preset.joint == Joint::Waist;
    cam.yaw_deg = axial ? -50.0f : (preset.side == Side::Left ? 62.0f : -62.0f);
    frameJoint();
  }
  primary_ = primaryAngle(preset);
  arc_valid_ = driven_ >= 0 && child_ >= 0 && arcAxis(preset, Eigen::Vector3d::Zero());
}

// The primary angle's axis in the parent's frame: pose +10° of it from `clinical` (the angles
// before it in the sequence as they are: the shoulder's elevation turns about an axis in the
// plane of elevation, so the arc lies where the arm is raised) and read the rotation back.
bool HumanoidView::arcAxis(const JointPreset& preset, Eigen::Vector3d clinical) {
  for (int k = primary_; k < 3; ++k) clinical[k] = 0;
  clinical[primary_] = 10;
  const auto raw = render::rawFromClinical(preset, clinical);
  if (!raw || driven_ < 0) return false;
  render::SkeletonPose at = render::bindPose(mesh_), from = render::bindPose(mesh_);
  render::applyJointAngles(mesh_, preset, *raw, &at);
  clinical[primary_] = 0;
  if (const auto base = render::rawFromClinical(preset, clinical))
    render::applyJointAngles(mesh_, preset, *base, &from);
  const std::size_t j = static_cast<std::size_t>(driven_);
  arc_axis_local_ = rotationAxis(at.local_rotation[j] * glm::transpose(from.local_rotation[j]));
  return true;
}

// The segments over the primary angle's normal range (both ends and halfway), in each plane an
// earlier angle of the sequence names (the shoulder: the abduction and the flexion plane).
void HumanoidView::collectFramingPoints(const JointPreset& preset) {
  segment_joints_ = segmentJoints(mesh_, driven_);
  framing_points_.clear();
  const int k = primaryAngle(preset);
  const ClinicalAngle& primary = preset.angles[static_cast<std::size_t>(k)];
  normal_positive_deg_ = primary.normal.positive_deg;
  normal_negative_deg_ = primary.normal.negative_deg;
  std::vector<Eigen::Vector3d> poses;
  for (double plane : {0.0, k > 0 ? preset.angles[0].normal.positive_deg : 0.0})
    for (double f : {0.0, 0.5, 1.0, -0.5, -1.0}) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      if (k > 0) c[0] = plane;
      c[k] = f > 0 ? f * primary.normal.positive_deg : f * primary.normal.negative_deg;
      poses.push_back(c);
    }
  for (const Eigen::Vector3d& c : poses) {
    render::SkeletonPose p = render::bindPose(mesh_);
    if (const auto raw = render::rawFromClinical(preset, c))
      render::applyJointAngles(mesh_, preset, *raw, &p);
    const std::vector<glm::mat4> g = render::jointGlobals(mesh_, p);
    for (int j : segment_joints_)
      framing_points_.push_back(toWorld(g[static_cast<std::size_t>(j)]));
  }
}

std::vector<glm::vec3> HumanoidView::segmentPoints() const {
  std::vector<glm::vec3> points;
  for (int j : segment_joints_) points.push_back(toWorld(globals_[static_cast<std::size_t>(j)]));
  return points;
}

void HumanoidView::lookFrom(render::ClinicalView view) {
  scene_->camera().lookFrom(view, configured_side_ == static_cast<int>(Side::Left));
  frameJoint();
}

void HumanoidView::wholeBody() {
  scene_->camera() = render::OrbitCamera{};
  fit_pending_ = false;
  // the whole figure standing: feet to the crown, arms' span
  const std::vector<glm::vec3> body = {
      {0, 0, 0}, {0, 1.8f, 0}, {-0.45f, 1.4f, 0}, {0.45f, 1.4f, 0}};
  scene_->camera().fit(body, last_aspect_ > 0 ? last_aspect_ : 1.5f, 0.9f);
}

void HumanoidView::advance(double seconds) {
  if (turntable) scene_->camera().turn(static_cast<float>(seconds));
}

void HumanoidView::update(const ExamSession& session, const PanelState& ui) {
  const JointPreset& preset = session.isbPreset();
  if (configured_joint_ != static_cast<int>(preset.joint) ||
      configured_side_ != static_cast<int>(preset.side))
    configureFor(session);
  show_ghost_ = ui.teaching.show_ghost;
  show_gizmo_ = ui.teaching.show_gizmo;
  show_arc_ = ui.teaching.show_arc || present;
  pose_ = render::bindPose(mesh_);
  gimbal_.reset();
  if (const auto& r = session.jointRotation()) {
    const Eigen::Matrix3d rotation = presetRotation(preset, *r);
    const Eigen::Vector3d raw = decomposeEuler(rotation, preset.sequence).deg();
    render::applyJointAngles(mesh_, preset, raw, &pose_);
    if (primary_ > 0) arc_valid_ = child_ >= 0 && arcAxis(preset, clinicalAngles(preset, raw));
    if (show_gimbal && !present) {
      const auto& seq = allEulerSequences()[static_cast<std::size_t>(ui.teaching.teach_first)];
      const Eigen::Vector3d a = decomposeEuler(rotation, seq).deg();
      gimbal_ = gimbalRings(seq.axes, glm::dvec3(a[0], a[1], a[2]));
    }
  }
  palette_ = render::skinningPalette(mesh_, pose_);
  // the joints' transforms from the palette (what jointGlobals() does), not a second walk
  globals_.resize(palette_.size());
  for (std::size_t j = 0; j < palette_.size(); ++j)
    globals_[j] = palette_[j] * mesh_.joints[j].bind_global;
  // the arc shows the primary angle's ROM, in the ISB clinical sense of the preset
  const auto& e = session.rom().extents()[static_cast<std::size_t>(primary_)];
  const ClinicalAngle* shown = session.clinical(primary_);
  arc_min_ = e.empty() ? 0 : e.min_deg;
  arc_max_ = e.empty() ? 0 : e.max_deg;
  // the ROM table may be in another sequence than the ISB preset: the arc is drawn only when the
  // angle shown there is the preset's primary angle
  if (!shown || shown->name != preset.angles[static_cast<std::size_t>(primary_)].name)
    arc_min_ = arc_max_ = 0;
  landmark_.reset();
  if (const LiveCalibration* live = session.workflow().live(); live && live->armed())
    landmark_ = render::posedLandmark(mesh_, palette_, *live->armed());
}

glm::vec4 HumanoidView::background() const {
  return present ? glm::vec4(0.0f, 0.0f, 0.0f, 1.0f) : render::SceneInput{}.background;
}

void HumanoidView::draw(int x, int y, int w, int h, int framebuffer_h, int hidden_top,
                        bool cleared) {
  hidden_top = std::clamp(hidden_top, 0, std::max(0, h - 1));
  const int shown_h = h - hidden_top;  // the camera frames the rows below the overlay
  const float aspect = shown_h > 0 ? static_cast<float>(w) / static_cast<float>(shown_h) : 1.0f;
  // a new view size (a resize, presentation mode) frames the joint again
  if (std::abs(aspect - last_aspect_) > 0.01f * aspect) fit_pending_ = true;
  if (close_up && driven_ >= 0) {
    scene_->camera().fit(closeUpPoints(), aspect, kCloseUpFill);
    fit_pending_ = false;
  } else if (fit_pending_ && !framing_points_.empty()) {
    scene_->camera().fit(framing_points_, aspect, kJointFill);
    fit_pending_ = false;
  }
  last_aspect_ = aspect;
  render::SceneInput in;
  in.background = background();  // black in presentation mode: the high-contrast theme
  in.clear = !cleared;
  in.hidden_top_px = hidden_top;
  in.mark_drawn = mark_drawn;
  in.palette = palette_;
  if (show_ghost_) in.neutral_palette = neutral_palette_;
  in.highlighted_part = highlight_part_;
  in.landmark = landmark_;
  in.show.ghost = show_ghost_;
  in.ghost_moving_joint = driven_;  // elsewhere the neutral pose is the posed body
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
    if (show_arc_ && arc_valid_) {  // the normal range shows even before any ROM is reached
      render::RomArc reached = in.arc.value_or(render::RomArc{});
      if (!in.arc) {
        const int parent = mesh_.joints[static_cast<std::size_t>(driven_)].parent;
        const glm::mat3 parent_rot =
            parent >= 0 ? glm::mat3(globals_[static_cast<std::size_t>(parent)]) : glm::mat3(1.0f);
        const glm::vec3 bind_at = mesh_.joints[static_cast<std::size_t>(driven_)].bind_position;
        const glm::vec3 child_bind = mesh_.joints[static_cast<std::size_t>(child_)].bind_position;
        reached.centre = glm::vec3(g[3]);
        reached.axis = parent_rot * arc_axis_local_;
        reached.start_direction = parent_rot * (child_bind - bind_at);
        reached.radius = 0.8f * glm::length(child_bind - bind_at);
      }
      in.normal_range = normalRangeArc(reached);
      in.show.arc = true;
    }
    gimbal_batch_.clear();
    if (gimbal_) addGimbal(glm::vec3(g[3]));
    in.overlay = &gimbal_batch_;
  }
  const int gl_y = framebuffer_h - (y + h);
  scene_->draw(in, x, gl_y, w, h);
  const glm::mat4 projection = scene_->projection(w, h, hidden_top);
  content_rect_ = contentRect(
      projection, projection * scene_->camera().view() * render::md5ToWorld(), x, gl_y, w, h, in);
}

// The driven joint and its subtree as posed (the elbow: the forearm and the hand), each frame.
// A subtree shorter than kCloseUpMinSpanM (the wrist's hand, the ankle's foot) would show no
// angle: the proximal bones' near part is added, up from the joint, until the points span it.
std::vector<glm::vec3> HumanoidView::closeUpPoints() const {
  std::vector<bool> carried(mesh_.joints.size(), false);
  std::vector<glm::vec3> near;
  glm::vec3 lo(1e9f), hi(-1e9f);
  const auto add = [&](const glm::vec3& p) {
    near.push_back(p);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (std::size_t j = static_cast<std::size_t>(driven_); j < mesh_.joints.size(); ++j) {
    const int parent = mesh_.joints[j].parent;  // joints come after their parents
    carried[j] = static_cast<int>(j) == driven_ ||
                 (parent >= 0 && carried[static_cast<std::size_t>(parent)]);
    if (carried[j]) add(toWorld(globals_[j]));
  }
  for (int from = driven_, up = mesh_.joints[static_cast<std::size_t>(driven_)].parent;
       up >= 0 && glm::length(hi - lo) < kCloseUpMinSpanM;
       from = up, up = mesh_.joints[static_cast<std::size_t>(up)].parent) {
    const glm::vec3 a = toWorld(globals_[static_cast<std::size_t>(from)]);
    const glm::vec3 b = toWorld(globals_[static_cast<std::size_t>(up)]);
    for (int step = 1; step <= 10 && glm::length(hi - lo) < kCloseUpMinSpanM; ++step)
      add(glm::mix(a, b, 0.1f * static_cast<float>(step)));
  }
  return near;
}

// The joints (posed and neutral) padded by the skin's reach from them, the arcs by their radii;
// the whole viewport when a point is behind the camera.
std::array<int, 4> HumanoidView::contentRect(const glm::mat4& projection,
                                             const glm::mat4& clip_from_md5, int x, int y, int w,
                                             int h, const render::SceneInput& in) const {
  constexpr float kSkinReach = 0.22f;  // m: the trunk's half-depth, a hand past its joint
  constexpr int kMarginPx = 6;         // the edges' own blur and the tubes' width
  glm::vec2 lo(1e9f), hi(-1e9f);
  bool behind = false;
  const auto add = [&](const glm::vec3& p, float reach) {
    const glm::vec4 c = clip_from_md5 * glm::vec4(p, 1.0f);
    if (c.w <= 1e-3f) {
      behind = true;
      return;
    }
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    // a sphere of the reach about the point (the view is rigid: the projection's scale alone)
    const glm::vec2 pad(reach * projection[0][0] / c.w, reach * projection[1][1] / c.w);
    // 1.5: a margin for the perspective of a reach towards or away from the camera
    lo = glm::min(lo, ndc - glm::abs(pad) * 1.5f);
    hi = glm::max(hi, ndc + glm::abs(pad) * 1.5f);
  };
  for (const glm::mat4& g : globals_) add(glm::vec3(g[3]), kSkinReach);
  if (!in.neutral_palette.empty())
    for (const glm::mat4& g : neutral_globals_) add(glm::vec3(g[3]), kSkinReach);
  for (const auto& arc : {in.arc, in.normal_range})
    if (arc) add(arc->centre, arc->radius * 1.4f);  // the range's end ticks stand out
  if (in.show.gizmo && in.gizmo)                    // the arrows' tips, heads included
    for (int k = 0; k < 3; ++k)
      add(glm::vec3((*in.gizmo)[3] + (*in.gizmo)[k] * (in.gizmo_length * 1.3f)), 0.03f);
  if (in.landmark) add(*in.landmark, 0.05f);
  if (behind) return {x, y, w, h};
  const int x0 =
      std::clamp(x + static_cast<int>(std::floor((lo.x + 1) * 0.5f * w)) - kMarginPx, x, x + w);
  const int x1 =
      std::clamp(x + static_cast<int>(std::ceil((hi.x + 1) * 0.5f * w)) + kMarginPx, x, x + w);
  const int y0 =
      std::clamp(y + static_cast<int>(std::floor((lo.y + 1) * 0.5f * h)) - kMarginPx, y, y + h);
  const int y1 =
      std::clamp(y + static_cast<int>(std::ceil((hi.y + 1) * 0.5f * h)) + kMarginPx, y, y + h);
  return {x0, y0, x1 - x0, y1 - y0};
}

std::optional<render::RomArc> HumanoidView::normalRangeArc(const render::RomArc& reached) const {
  if (!(normal_positive_deg_ + normal_negative_deg_ > 0)) return std::nullopt;
  render::RomArc range = reached;
  range.min_deg = static_cast<float>(-normal_negative_deg_);
  range.max_deg = static_cast<float>(normal_positive_deg_);
  range.radius = reached.radius * 1.1f;  // just outside the arc reached
  range.outline_colour = {0.3f, 1.0f, 0.45f, 0.95f};
  return range;
}

// Three rings about the joint in the proximal segment's ISB frame (the moving segment's at
// neutral): X red, Y green, Z blue; the middle one amber near gimbal lock, red at it.
void HumanoidView::addGimbal(const glm::vec3& centre) {
  const glm::mat3 base =
      glm::mat3(render::isbGizmoFrame(neutral_globals_[static_cast<std::size_t>(driven_)]));
  const glm::vec3 child_bind =
      mesh_.joints[static_cast<std::size_t>(child_ >= 0 ? child_ : driven_)].bind_position;
  const float length =
      glm::length(child_bind - mesh_.joints[static_cast<std::size_t>(driven_)].bind_position);
  const float outer = std::max(0.08f, 0.45f * length);
  static const glm::vec4 kAxisColour[3] = {
      {1.0f, 0.3f, 0.3f, 1.0f}, {0.35f, 1.0f, 0.4f, 1.0f}, {0.4f, 0.65f, 1.0f, 1.0f}};
  for (std::size_t k = 0; k < 3; ++k) {
    const GimbalRing& ring = gimbal_->rings[k];
    glm::vec4 colour = kAxisColour[ring.axis_letter];
    if (k == 1 && gimbal_->near_lock) colour = {1.0f, 0.7f, 0.1f, 1.0f};
    if (k == 1 && gimbal_->locked) colour = {1.0f, 0.15f, 0.1f, 1.0f};
    const float radius = outer * (1.0f - 0.18f * static_cast<float>(k));
    const float tube = 0.045f * outer;
    render::addRing(gimbal_batch_, centre, base * ring.axis, radius, tube, colour);
    const glm::vec3 spoke = base * ring.spoke;  // a knob on the ring that turns with it
    const std::array<glm::vec3, 2> knob = {centre + 0.88f * radius * spoke,
                                           centre + 1.12f * radius * spoke};
    render::addTube(gimbal_batch_, knob, false, 2.5f * tube, colour);
  }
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
