#include "render/humanoid/pose.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <string>

#include <Eigen/LU>

#include "core/geometry/euler.h"

namespace romscope::render {
namespace {

// Columns: where ISB X (anterior), Y (superior), Z (right) point in model space.
Eigen::Matrix3d isbAxesInModel() {
  Eigen::Matrix3d a;
  a << 0, 0, -1,  //
      -1, 0, 0,   //
      0, 1, 0;
  return a;
}

std::string sideSuffix(Side side) {
  return side == Side::Right ? "_R" : "_L";
}

double toRad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

// The scapulohumeral rhythm: of the humerus's elevation from the thorax above the first 30°
// (the setting phase, glenohumeral alone), the shoulder girdle takes a third, the glenohumeral
// joint two thirds (Inman, Saunders & Abbott 1944: about 2:1). The girdle turns at the
// clavicle's medial end about the humerus's axis of elevation, lifting the shoulder; the
// glenohumeral joint turns by what is left, so the humerus points where the measured angles put
// it (the figure's pose changes, not the angles). With the girdle's pull on the chest wall
// (md5_body.cpp) the armpit hardly folds at 150° (tests/render/humanoid/armpit_test.cpp).
constexpr double kSettingPhaseDeg = 30.0;
constexpr double kGirdleShare = 1.0 / 3.0;

void applyScapulohumeralRhythm(const SkinnedMesh& mesh, Side side, SkeletonPose* pose,
                               int shoulder) {
  const int clavicle = mesh.jointIndex("clavicle" + sideSuffix(side));
  if (clavicle < 0 || mesh.joints[static_cast<std::size_t>(shoulder)].parent != clavicle) return;
  glm::mat3& humerus = pose->local_rotation[static_cast<std::size_t>(shoulder)];
  const glm::vec3 down(0, 0, -1);  // the hanging humerus, model axes
  const double elevation_deg =
      std::acos(std::clamp(static_cast<double>(glm::dot(humerus * down, down)), -1.0, 1.0)) *
      180.0 / std::numbers::pi;
  const double girdle_deg = std::max(0.0, elevation_deg - kSettingPhaseDeg) * kGirdleShare;
  // about the humerus's own axis of elevation (anterior in abduction, lateral in flexion)
  const glm::vec3 axis = glm::cross(down, humerus * down);
  if (girdle_deg <= 0 || glm::length(axis) < 1e-6f) {
    pose->local_rotation[static_cast<std::size_t>(clavicle)] = glm::mat3(1.0f);
    return;
  }
  const glm::mat3 girdle(
      glm::rotate(glm::mat4(1.0f), static_cast<float>(toRad(girdle_deg)), glm::normalize(axis)));
  pose->local_rotation[static_cast<std::size_t>(clavicle)] = girdle;
  humerus = glm::transpose(girdle) * humerus;
}

}  // namespace

SkeletonPose bindPose(const SkinnedMesh& mesh) {
  return SkeletonPose{std::vector<glm::mat3>(mesh.joints.size(), glm::mat3(1.0f))};
}

std::vector<glm::mat4> skinningPalette(const SkinnedMesh& mesh, const SkeletonPose& pose) {
  // skin_j = skin_parent · T(p_j) · R_j · T(−p_j): rotation about the bind position, model axes
  std::vector<glm::mat4> skin(mesh.joints.size(), glm::mat4(1.0f));
  for (std::size_t j = 0; j < mesh.joints.size(); ++j) {
    const SkeletonJoint& joint = mesh.joints[j];
    const glm::mat3 r = j < pose.local_rotation.size() ? pose.local_rotation[j] : glm::mat3(1.0f);
    glm::mat4 local(r);
    local[3] = glm::vec4(joint.bind_position - r * joint.bind_position, 1.0f);
    skin[j] = joint.parent >= 0 ? skin[static_cast<std::size_t>(joint.parent)] * local : local;
  }
  return skin;
}

std::vector<glm::mat4> jointGlobals(const SkinnedMesh& mesh, const SkeletonPose& pose) {
  std::vector<glm::mat4> globals = skinningPalette(mesh, pose);
  for (std::size_t j = 0; j < globals.size(); ++j)
    globals[j] = globals[j] * mesh.joints[j].bind_global;
  return globals;
}

int drivenJoint(const SkinnedMesh& mesh, Joint joint, Side side) {
  const std::string s = sideSuffix(side);
  switch (joint) {
    case Joint::Neck:
      return mesh.jointIndex("neck");
    case Joint::Waist:
      return mesh.jointIndex("lumbar");
    case Joint::Shoulder:
      return mesh.jointIndex("shoulder" + s);
    case Joint::Elbow:
      return mesh.jointIndex("elbow" + s);
    case Joint::Wrist:
      return mesh.jointIndex("wrist" + s);
    case Joint::Hip:
      return mesh.jointIndex("hip" + s);
    case Joint::Knee:
      return mesh.jointIndex("knee" + s);
    case Joint::Ankle:
      return mesh.jointIndex("ankle" + s);
  }
  return -1;
}

glm::mat3 isbToModel(const Eigen::Matrix3d& r_isb) {
  const Eigen::Matrix3d a = isbAxesInModel();
  const Eigen::Matrix3d m = a * r_isb * a.transpose();
  glm::mat3 out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = static_cast<float>(m(r, c));
  return out;
}

void applyJointAngles(const SkinnedMesh& mesh, const JointPreset& preset,
                      const Eigen::Vector3d& raw_deg, SkeletonPose* pose) {
  const int joint = drivenJoint(mesh, preset.joint, preset.side);
  if (joint < 0) return;
  if (pose->local_rotation.size() != mesh.joints.size())
    pose->local_rotation.resize(mesh.joints.size(), glm::mat3(1.0f));
  const Eigen::Vector3d raw_rad = raw_deg.unaryExpr(&toRad);
  const Eigen::Matrix3d m = Eigen::Vector3d(1, 1, -1).asDiagonal();
  // undo presetRotation's mirroring: R = M·R'·M (M is its own inverse)
  auto unmirror = [&](const Eigen::Matrix3d& r) -> Eigen::Matrix3d {
    return preset.mirror ? Eigen::Matrix3d(m * r * m) : r;
  };
  Eigen::Matrix3d full = unmirror(composeEuler(preset.sequence, raw_rad));

  const int twist = preset.joint == Joint::Elbow
                        ? mesh.jointIndex("forearm_twist" + sideSuffix(preset.side))
                        : -1;
  if (twist >= 0) {
    pose->local_rotation[static_cast<std::size_t>(twist)] = glm::mat3(1.0f);
    // Split only when the axial rotation comes last (about the forearm's own Y): then
    // R = R_rest·Ry(a3) = [R_rest·Ry(a3/2)]·Ry(a3/2) and, the twist joint lying on the forearm
    // axis through the elbow, the wrist's transform is unchanged.
    if (preset.sequence.axes[2] == 1 && !preset.sequence.proper()) {
      const Eigen::Matrix3d half = unmirror(axisRotation(1, raw_rad[2] / 2));
      full = full * half.transpose();
      pose->local_rotation[static_cast<std::size_t>(twist)] = isbToModel(half);
    }
  }
  pose->local_rotation[static_cast<std::size_t>(joint)] = isbToModel(full);
  if (preset.joint == Joint::Shoulder) applyScapulohumeralRhythm(mesh, preset.side, pose, joint);
}

std::optional<Eigen::Vector3d> rawFromClinical(const JointPreset& preset,
                                               const Eigen::Vector3d& clinical_deg) {
  Eigen::Matrix3d c;
  Eigen::Vector3d offset;
  for (int k = 0; k < 3; ++k) {
    const ClinicalAngle& a = preset.angles[static_cast<std::size_t>(k)];
    for (int j = 0; j < 3; ++j) c(k, j) = a.coefficient[static_cast<std::size_t>(j)];
    offset[k] = a.offset_deg;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(c);
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::Vector3d(lu.solve(clinical_deg - offset));
}

}  // namespace romscope::render
