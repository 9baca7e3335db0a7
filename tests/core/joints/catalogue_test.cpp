// Tests core/joints/catalogue.cpp: physical motions give the clinical angle with the right sign
// on both sides, in ISB and paper mode.
#include "core/joints/catalogue.h"

#include <set>

#include <doctest/doctest.h>

#include "core/geometry/rotation.h"

using namespace romscope;

namespace {

Eigen::Vector3d clinical(Joint j, Side s, const Eigen::Matrix3d& R,
                         AngleMode mode = AngleMode::Isb) {
  const JointPreset p = jointPreset(j, s, mode);
  return clinicalAngles(p, decomposeEuler(presetRotation(p, R), p.sequence).deg());
}

Eigen::Matrix3d about(int axis, double deg) {
  return axisRotation(axis, deg * kRadPerDeg);
}

}  // namespace

TEST_CASE("every joint, side and mode has a complete preset") {
  for (Joint j : allJoints())
    for (Side s : {Side::Right, Side::Left})
      for (AngleMode m : {AngleMode::Isb, AngleMode::Paper}) {
        const JointPreset p = jointPreset(j, s, m);
        CHECK_FALSE(p.name.empty());
        CHECK_FALSE(p.proximal_segment.empty());
        CHECK_FALSE(p.distal_segment.empty());
        std::set<std::string> columns;
        for (const auto& a : p.angles) {
          CHECK_FALSE(a.name.empty());
          CHECK_FALSE(a.name_zh.empty());
          CHECK_FALSE(a.normal.source.empty());
          columns.insert(a.column);
        }
        CHECK(columns.size() == 3);
        if (m == AngleMode::Paper) CHECK(p.sequence.name() == "ZYX");
      }
  CHECK(jointPreset(Joint::Elbow, Side::Right).sequence.name() == "ZXY");
  CHECK(jointPreset(Joint::Shoulder, Side::Right).sequence.name() == "YXY");
  CHECK(jointPreset(Joint::Knee, Side::Left).mirror);
  CHECK_FALSE(jointPreset(Joint::Neck, Side::Left).mirror);
}

TEST_CASE("parsing joint, side and mode names") {
  CHECK(parseJoint("Elbow") == Joint::Elbow);
  CHECK(parseJoint("trunk") == Joint::Waist);
  CHECK_FALSE(parseJoint("finger"));
  CHECK(parseSide("L") == Side::Left);
  CHECK_FALSE(parseSide("up"));
  CHECK(parseAngleMode("paper") == AngleMode::Paper);
  CHECK_FALSE(parseAngleMode("x"));
}

TEST_CASE(
    "flexion is positive for hip, elbow, wrist, knee, neck and waist; dorsiflexion for ankle") {
  // +Z swings a hanging segment anteriorly; the knee, neck and trunk flex the other way
  CHECK(clinical(Joint::Hip, Side::Right, about(2, 30))[0] == doctest::Approx(30));
  CHECK(clinical(Joint::Elbow, Side::Right, about(2, 120))[0] == doctest::Approx(120));
  CHECK(clinical(Joint::Wrist, Side::Left, about(2, 50))[0] == doctest::Approx(50));
  CHECK(clinical(Joint::Knee, Side::Right, about(2, -40))[0] == doctest::Approx(40));
  CHECK(clinical(Joint::Knee, Side::Left, about(2, -40))[0] == doctest::Approx(40));
  CHECK(clinical(Joint::Neck, Side::Right, about(2, -30))[0] == doctest::Approx(30));
  CHECK(clinical(Joint::Waist, Side::Right, about(2, 20))[0] == doctest::Approx(-20));  // extension
  CHECK(clinical(Joint::Ankle, Side::Right, about(2, 15))[0] == doctest::Approx(15));
}

TEST_CASE("left side is mirrored: adduction and internal rotation positive on both sides") {
  // right limb: medial is −Z, so adduction swings −Y toward −Z: +X; on the left limb medial is +Z
  CHECK(clinical(Joint::Hip, Side::Right, about(0, 20))[1] == doctest::Approx(20));
  CHECK(clinical(Joint::Hip, Side::Left, about(0, -20))[1] == doctest::Approx(20));
  CHECK(clinical(Joint::Hip, Side::Right, about(1, 25))[2] == doctest::Approx(25));
  CHECK(clinical(Joint::Hip, Side::Left, about(1, -25))[2] == doctest::Approx(25));
  // flexion is unchanged by the mirror
  CHECK(clinical(Joint::Hip, Side::Left, about(2, 30))[0] == doctest::Approx(30));
  // elbow: pronation positive on both sides
  CHECK(clinical(Joint::Elbow, Side::Right, about(1, 60))[2] == doctest::Approx(60));
  CHECK(clinical(Joint::Elbow, Side::Left, about(1, -60))[2] == doctest::Approx(60));
}

TEST_CASE("shoulder ISB Y-X-Y: plane of elevation, elevation, axial rotation") {
  const Eigen::Vector3d flexion = clinical(Joint::Shoulder, Side::Right, about(2, 90));
  CHECK(flexion[0] == doctest::Approx(90));  // sagittal plane
  CHECK(flexion[1] == doctest::Approx(90));
  CHECK(flexion[2] == doctest::Approx(0).epsilon(1e-9));
  const Eigen::Vector3d abduction = clinical(Joint::Shoulder, Side::Right, about(0, -120));
  CHECK(std::abs(abduction[0]) < 1e-9);  // frontal plane
  CHECK(abduction[1] == doctest::Approx(120));
  CHECK(std::abs(abduction[2]) < 1e-9);
  const Eigen::Vector3d left = clinical(Joint::Shoulder, Side::Left, about(0, 120));
  CHECK(left[1] == doctest::Approx(120));
  CHECK(std::abs(left[0]) < 1e-9);
  // internal rotation about the raised humerus' long axis
  const Eigen::Vector3d rotated =
      clinical(Joint::Shoulder, Side::Right, about(0, -90) * about(1, 30));
  CHECK(rotated[1] == doctest::Approx(90));
  CHECK(rotated[2] == doctest::Approx(30));
  CHECK_FALSE(jointPreset(Joint::Shoulder, Side::Right).note.empty());
}

TEST_CASE("paper mode Z-Y-X: flexion, axial rotation, ab/adduction") {
  const Eigen::Vector3d a =
      clinical(Joint::Elbow, Side::Right, about(2, 60) * about(1, 20), AngleMode::Paper);
  CHECK(a[0] == doctest::Approx(60));
  CHECK(a[1] == doctest::Approx(20));
  CHECK(a[2] == doctest::Approx(0).epsilon(1e-9));
  const JointPreset p = jointPreset(Joint::Knee, Side::Right, AngleMode::Paper);
  CHECK(p.angles[0].positive == "flexion");
  CHECK(p.angles[0].coefficient[0] == -1);
}

TEST_CASE("percent of normal uses the direction's own norm") {
  const JointPreset p = jointPreset(Joint::Hip, Side::Right);
  CHECK(percentOfNormal(p.angles[0], 60) == doctest::Approx(50));   // flexion 120
  CHECK(percentOfNormal(p.angles[0], -15) == doctest::Approx(50));  // extension 30
  const JointPreset k = jointPreset(Joint::Knee, Side::Right);
  CHECK(std::isnan(percentOfNormal(k.angles[0], -3)));  // no extension norm beyond 0°
}
