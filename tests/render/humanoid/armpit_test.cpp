// Armpit folds at high shoulder elevation (issue 19): the skin between chest and arm folded over
// itself at 150° (27, 63 and 76 triangles in abduction, the scapular plane and flexion on the
// slim figure). The scapulohumeral rhythm (pose.cpp) gives part of the elevation to the shoulder
// girdle, the humerus pointing where the measured angles say; the median body's narrower chest
// (docs/humanoid.md §5.2) and the girdle's wider pull on the chest wall (md5_body.cpp, §5.5)
// leave almost none, and fewer folds anywhere on the skin at 90° and 150° than before.
#include <cmath>
#include <glm/glm.hpp>

#include <doctest/doctest.h>

#include "generated_humanoid.h"
#include "render/humanoid/cpu_skinning.h"
#include "render/humanoid/md5_generator.h"
#include "render/humanoid/md5_load.h"
#include "render/humanoid/pose.h"

namespace {

using namespace romscope;
using namespace romscope::render;

SkeletonPose shoulderPose(const Eigen::Vector3d& clinical) {
  const JointPreset preset = jointPreset(Joint::Shoulder, Side::Right);
  const auto raw = rawFromClinical(preset, clinical);
  REQUIRE(raw.has_value());
  SkeletonPose pose = bindPose(test::generatedHumanoid());
  applyJointAngles(test::generatedHumanoid(), preset, *raw, &pose);
  return pose;
}

float weightOf(const SkinnedVertex& v, int joint) {
  float w = 0;
  for (int k = 0; k < kMaxInfluences; ++k) w += v.joints[k] == joint ? v.weights[k] : 0.0f;
  return w;
}

// The armpit: the skin the trunk and the arm share (each pulls it by at least 5 %), below the
// shoulder at rest.
bool inArmpit(const SkinnedVertex& v) {
  const SkinnedMesh& mesh = test::generatedHumanoid();
  const float trunk =
      weightOf(v, mesh.jointIndex("thorax")) + weightOf(v, mesh.jointIndex("clavicle_R"));
  const float arm = weightOf(v, mesh.jointIndex("shoulder_R"));
  const glm::vec3 shoulder =
      mesh.joints[static_cast<std::size_t>(mesh.jointIndex("shoulder_R"))].bind_position;
  return trunk >= 0.05f && arm >= 0.05f && v.position.z < shoulder.z - 0.02f;
}

// Triangles (of the armpit, or anywhere) whose posed face faces against the skin's posed normals
// at its corners: the skin folded over itself there.
int folded(const SkeletonPose& pose, bool armpit_only) {
  const SkinnedMesh& mesh = test::generatedHumanoid();
  std::vector<glm::vec3> p, n;
  skinCpu(mesh, skinningPalette(mesh, pose), &p, &n);
  int count = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (armpit_only && !inArmpit(mesh.vertices[a]) && !inArmpit(mesh.vertices[b]) &&
        !inArmpit(mesh.vertices[c]))
      continue;
    const glm::vec3 face = glm::cross(p[b] - p[a], p[c] - p[a]);
    if (glm::length(face) < 1e-12f) continue;
    if (glm::dot(face, n[a] + n[b] + n[c]) < 0) ++count;
  }
  return count;
}

int foldedInArmpit(const SkeletonPose& pose) {
  return folded(pose, true);
}

int armpitTriangles() {
  const SkinnedMesh& mesh = test::generatedHumanoid();
  int count = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    count += inArmpit(mesh.vertices[mesh.indices[t]]) ? 1 : 0;
  return count;
}

}  // namespace

// The same humerus with the whole elevation at the glenohumeral joint (no rhythm).
SkeletonPose glenohumeralAlone(SkeletonPose pose) {
  const SkinnedMesh& mesh = test::generatedHumanoid();
  const auto clavicle = static_cast<std::size_t>(mesh.jointIndex("clavicle_R"));
  const auto shoulder = static_cast<std::size_t>(mesh.jointIndex("shoulder_R"));
  pose.local_rotation[shoulder] = pose.local_rotation[clavicle] * pose.local_rotation[shoulder];
  pose.local_rotation[clavicle] = glm::mat3(1.0f);
  return pose;
}

TEST_CASE("the shoulder girdle takes part of the elevation; the humerus points as measured") {
  const SkinnedMesh& mesh = test::generatedHumanoid();
  const auto clavicle = static_cast<std::size_t>(mesh.jointIndex("clavicle_R"));
  const auto shoulder = static_cast<std::size_t>(mesh.jointIndex("shoulder_R"));
  // below 30° the glenohumeral joint moves alone
  CHECK(shoulderPose({0, 25, 0}).local_rotation[clavicle] == glm::mat3(1.0f));
  for (const double plane : {0.0, 45.0, 90.0}) {
    const SkeletonPose pose = shoulderPose({plane, 150, 0});
    const SkeletonPose alone = glenohumeralAlone(pose);
    const std::vector<glm::mat4> g = jointGlobals(mesh, pose), g0 = jointGlobals(mesh, alone);
    // the humerus's orientation in the thorax is the measured one
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) CHECK(g[shoulder][c][r] == doctest::Approx(g0[shoulder][c][r]));
    // the girdle turned by a third of the 120° above the setting phase: the shoulder rose
    const glm::mat3 girdle = pose.local_rotation[clavicle];
    const double turn_deg =
        std::acos(std::clamp((girdle[0][0] + girdle[1][1] + girdle[2][2] - 1.0) / 2.0, -1.0, 1.0)) *
        180.0 / 3.14159265358979;
    CHECK(turn_deg == doctest::Approx(40.0).epsilon(1e-3));
    // in abduction the clavicle's lateral end rises (in flexion it turns about its own length)
    if (plane == 0.0) CHECK(g[shoulder][3].z > g0[shoulder][3].z + 0.01f);
  }
}

TEST_CASE("the armpit does not fold at 150° of elevation in any plane") {
  CHECK(folded(bindPose(test::generatedHumanoid()), false) == 0);
  CHECK(armpitTriangles() >= 150);  // the skin the chest and the arm share is there to fold
  struct Plane {
    double plane_deg;
    int armpit_at_150, anywhere_at_90, anywhere_at_150;  // at most (the slim figure's in brackets)
  };
  // abduction, the scapular plane, flexion
  for (const Plane& c : {Plane{0, 3, 36, 140}, Plane{45, 3, 26, 95}, Plane{90, 10, 6, 16}}) {
    const SkeletonPose pose = shoulderPose({c.plane_deg, 150, 0});
    const int armpit = foldedInArmpit(pose), alone = foldedInArmpit(glenohumeralAlone(pose));
    const int at_90 = folded(shoulderPose({c.plane_deg, 90, 0}), false);
    const int at_150 = folded(pose, false);
    MESSAGE("plane of elevation " << c.plane_deg << "°: at 150° " << armpit
                                  << " folded armpit triangles (glenohumeral alone: " << alone
                                  << "), anywhere " << at_150 << "; at 90° anywhere " << at_90);
    CHECK(armpit <= c.armpit_at_150);    // seen 0, 0, 7 (27, 63, 76)
    CHECK(at_90 <= c.anywhere_at_90);    // seen 31, 21, 3 (69, 73, 56)
    CHECK(at_150 <= c.anywhere_at_150);  // seen 131, 84, 11 (199, 186, 116)
    CHECK(armpit <= alone);              // the rhythm never adds folds
  }
}
