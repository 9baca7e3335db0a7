#pragma once
// Posing the humanoid from clinical joint angles. A local rotation turns a joint's subtree about
// the joint's bind position, in model axes, on top of its parent chain; identity everywhere is
// the bind (anatomical) pose.
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/joints/catalogue.h"
#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

struct SkeletonPose {
  std::vector<glm::mat3> local_rotation;  // one per joint
};

SkeletonPose bindPose(const SkinnedMesh& mesh);
// Model-space transform of each joint (= bind_global at the bind pose).
std::vector<glm::mat4> jointGlobals(const SkinnedMesh& mesh, const SkeletonPose& pose);
// global × inverse_bind per joint: the bone matrices of linear blend skinning.
std::vector<glm::mat4> skinningPalette(const SkinnedMesh& mesh, const SkeletonPose& pose);

// The joint a catalogue joint drives: "neck", "lumbar", "shoulder_R", … ; −1 if absent.
int drivenJoint(const SkinnedMesh& mesh, Joint joint, Side side);

// ISB segment axes (X anterior, Y superior, Z right) → MD5 model axes (anterior −Y, superior +Z,
// right −X): A·R·Aᵀ.
glm::mat3 isbToModel(const Eigen::Matrix3d& r_isb);

// raw_deg: the pipeline's raw Euler angles (preset.sequence) of presetRotation(preset, R).
// Sets the driven joint's local rotation; for the elbow, half of the axial (pronation) part goes
// to forearm_twist_<S> so linear blend skinning does not collapse the forearm — exact, the wrist
// ends up where the full rotation puts it.
void applyJointAngles(const SkinnedMesh& mesh, const JointPreset& preset,
                      const Eigen::Vector3d& raw_deg, SkeletonPose* pose);

// The raw angles whose clinicalAngles() are clinical_deg; nullopt when the preset's linear map
// is not invertible.
std::optional<Eigen::Vector3d> rawFromClinical(const JointPreset& preset,
                                               const Eigen::Vector3d& clinical_deg);

}  // namespace romscope::render
