#include "render/humanoid/pose.h"

#include <cmath>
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
