// Tests core/exam/direction.cpp: the clinical directions of every joint and the one reading of a
// direction, with note (2) only where CN-2016 has it, and stored exams' readings.
#include "core/exam/direction.h"

#include <string>
#include <vector>

#include <doctest/doctest.h>

using namespace romscope;

namespace {

std::vector<std::string> slugs(Joint joint, Side side = Side::Right,
                               AngleMode mode = AngleMode::Isb) {
  std::vector<std::string> out;
  for (const Direction& d : jointDirections(jointPreset(joint, side, mode))) out.push_back(d.slug);
  return out;
}

Direction direction(Joint joint, const char* slug) {
  const auto d = findDirection(jointPreset(joint, Side::Right), slug);
  REQUIRE(d);
  return *d;
}

}  // namespace

TEST_CASE("every joint's directions: the sagittal motion first, both signs of each graded angle") {
  using V = std::vector<std::string>;
  CHECK(slugs(Joint::Elbow) == V{"flexion", "extension", "pronation", "supination"});
  CHECK(slugs(Joint::Wrist) == V{"flexion", "extension", "ulnar_deviation", "radial_deviation"});
  CHECK(slugs(Joint::Hip) == V{"flexion", "extension", "adduction", "abduction",
                               "internal_rotation", "external_rotation"});
  CHECK(slugs(Joint::Knee) == V{"flexion", "extension"});
  CHECK(slugs(Joint::Ankle) == V{"dorsiflexion", "plantarflexion", "inversion", "eversion"});
  for (Joint j : {Joint::Neck, Joint::Waist})
    CHECK(slugs(j) == V{"flexion", "extension", "right_lateral_flexion", "left_lateral_flexion",
                        "right_rotation", "left_rotation"});
  // ISB Y-X-Y: the six graded directions, four of them the elevation in a quadrant of planes
  CHECK(slugs(Joint::Shoulder) == V{"flexion", "extension", "abduction", "adduction",
                                    "internal_rotation", "external_rotation"});
  CHECK(slugs(Joint::Shoulder, Side::Right, AngleMode::Paper) ==
        V{"flexion", "extension", "internal_rotation", "external_rotation", "adduction",
          "abduction"});
  // the left side names the same motions
  for (Joint j : allJoints()) CHECK(slugs(j, Side::Left) == slugs(j, Side::Right));
}

TEST_CASE("a direction knows its angle and sign") {
  const JointPreset elbow = jointPreset(Joint::Elbow, Side::Right);
  const auto dirs = jointDirections(elbow);
  REQUIRE(dirs.size() == 4);
  CHECK(dirs[0].angle == 0);
  CHECK(dirs[0].sign == 1);
  CHECK(dirs[0].name == "flexion");
  CHECK(elbow.angles[0].name == "flexion/extension");
  CHECK(dirs[1].sign == -1);
  CHECK(dirs[3].angle == 2);
  CHECK(elbow.angles[2].negative == dirs[3].name);
  const auto hip = jointDirections(jointPreset(Joint::Hip, Side::Left));
  CHECK(hip[5].name == "external rotation");
  CHECK(hip[5].angle == 2);
  CHECK(hip[5].sign == -1);
}

TEST_CASE("findDirection takes a slug or a name in any case and spelling") {
  const JointPreset hip = jointPreset(Joint::Hip, Side::Right);
  for (const char* text :
       {"internal_rotation", "internal rotation", "Internal-Rotation", "INTERNAL ROTATION"}) {
    const auto d = findDirection(hip, text);
    REQUIRE(d);
    CHECK(d->slug == "internal_rotation");
    CHECK(d->sign == 1);
  }
  CHECK_FALSE(findDirection(hip, "pronation"));
  CHECK_FALSE(findDirection(jointPreset(Joint::Elbow, Side::Right), "varus"));  // no norm
  CHECK(directionSlug("right lateral flexion") == "right_lateral_flexion");
}

TEST_CASE("directionReading: the end position from the zero; note (2) as the standard has it") {
  const Direction flexion = direction(Joint::Wrist, "flexion");
  const Direction extension = direction(Joint::Wrist, "extension");
  const auto read = [](Joint j, const Direction& d, double lo, double hi) {
    return directionReading(j, d, lo, hi);
  };
  // through neutral: each direction's end position
  DirectionReading r = read(Joint::Wrist, flexion, -60, 70);
  CHECK(r.deg == doctest::Approx(70));
  CHECK_FALSE(r.confined);
  r = read(Joint::Wrist, extension, -60, 70);
  CHECK(r.deg == doctest::Approx(60));
  CHECK_FALSE(r.confined);
  // CN-2016 C.7 note 2, the standard's example: a wrist moving between 10° and 50° of flexion
  // reads flexion 50° (the grading counts the 40° arc) and extension −10°, confined
  r = read(Joint::Wrist, flexion, 10, 50);
  CHECK(r.deg == doctest::Approx(50));
  CHECK_FALSE(r.confined);
  r = read(Joint::Wrist, extension, 10, 50);
  CHECK(r.deg == doctest::Approx(-10));
  CHECK(r.confined);
  // the mirror image: between 15° and 45° of extension
  r = read(Joint::Wrist, extension, -45, -15);
  CHECK(r.deg == doctest::Approx(45));
  CHECK_FALSE(r.confined);
  r = read(Joint::Wrist, flexion, -45, -15);
  CHECK(r.deg == doctest::Approx(-15));
  CHECK(r.confined);
  // a joint that never moved reaches the zero on both sides: confined to neither
  r = read(Joint::Wrist, extension, 0, 0);
  CHECK(r.deg == 0);
  CHECK_FALSE(r.confined);
  // under half a degree short rounds to the table's 0°: not confined, as the grading reads it
  CHECK_FALSE(read(Joint::Wrist, extension, 0.4, 30).confined);
  CHECK(read(Joint::Wrist, extension, 0.6, 30).confined);
  // no extent (no valid frame)
  r = read(Joint::Wrist, flexion, RomExtent{}.min_deg, RomExtent{}.max_deg);
  CHECK(r.deg == 0);
  CHECK_FALSE(r.confined);
}

TEST_CASE("directionReading: the knee has no note (2), the elbow's is about its 90° zero") {
  // the emulator's seed-5 knee: never quite straight (1.9°), flexed to 124.1°
  const Direction knee_flexion = direction(Joint::Knee, "flexion");
  const Direction knee_extension = direction(Joint::Knee, "extension");
  DirectionReading r = directionReading(Joint::Knee, knee_flexion, 1.9, 124.1);
  CHECK(r.deg == doctest::Approx(124.1));
  CHECK_FALSE(r.confined);
  r = directionReading(Joint::Knee, knee_extension, 1.9, 124.1);
  CHECK(r.deg == doctest::Approx(-1.9));  // 1.9° short of full extension: the deficit
  CHECK_FALSE(r.confined);
  CHECK_FALSE(directionReading(Joint::Knee, knee_extension, 30, 90).confined);
  // the elbow: 20° short of straight is no confinement; never past 90° of flexion is
  const Direction elbow_flexion = direction(Joint::Elbow, "flexion");
  const Direction elbow_extension = direction(Joint::Elbow, "extension");
  r = directionReading(Joint::Elbow, elbow_extension, 20, 130);
  CHECK(r.deg == doctest::Approx(-20));
  CHECK_FALSE(r.confined);
  CHECK_FALSE(directionReading(Joint::Elbow, elbow_flexion, 20, 130).confined);
  CHECK(directionReading(Joint::Elbow, elbow_flexion, 20, 80).confined);
  CHECK(directionReading(Joint::Elbow, elbow_extension, 100, 120).confined);
  CHECK_FALSE(
      directionReading(Joint::Elbow, direction(Joint::Elbow, "supination"), 10, 70).confined);
  // neck and waist: C.7 does not grade them
  const Direction neck = jointDirections(jointPreset(Joint::Neck, Side::Right)).front();
  CHECK_FALSE(directionReading(Joint::Neck, neck, -40, -10).confined);
}

TEST_CASE("a stored trial's reading, in exams saved before the reading was the end position too") {
  Measurement m;
  m.direction = "extension";
  m.min_deg = 1.9, m.max_deg = 124.1;
  m.rom_deg = -1.9;  // saved now
  CHECK(storedReadingDeg(m) == doctest::Approx(-1.9));
  m.rom_deg = 0, m.confined = true;  // saved before: 0, confined
  CHECK(storedReadingDeg(m) == doctest::Approx(-1.9));
  CHECK_FALSE(measurementReading(Joint::Knee, m).confined);
  CHECK(measurementReading(Joint::Wrist, m).confined);
  m.direction = "flexion", m.confined = false;
  m.rom_deg = 124.1;  // now
  CHECK(storedReadingDeg(m) == doctest::Approx(124.1));
  m.rom_deg = 122.2;  // before: the arc from the nearer extreme
  CHECK(storedReadingDeg(m) == doctest::Approx(124.1));
  m.min_deg = -50, m.max_deg = -10, m.rom_deg = 40;  // the angle's sign the other way round
  CHECK(storedReadingDeg(m) == doctest::Approx(50));
  m.min_deg = -30, m.max_deg = 80, m.rom_deg = 80;  // through neutral: the same before and now
  CHECK(storedReadingDeg(m) == doctest::Approx(80));
}

TEST_CASE("the ISB shoulder's directions: elevation in a quadrant of planes, their own normals") {
  const JointPreset p = jointPreset(Joint::Shoulder, Side::Left);
  const auto flexion = findDirection(p, "flexion").value();
  CHECK(flexion.angle == 1);
  CHECK(flexion.plane_angle == 0);
  CHECK(flexion.normal_deg == 180);
  CHECK(flexion.inPlane(90));
  CHECK(flexion.inPlane(45));
  CHECK_FALSE(flexion.inPlane(135));
  CHECK_FALSE(flexion.inPlane(0));
  CHECK(findDirection(p, "extension")->normal_deg == 60);
  CHECK(findDirection(p, "abduction")->normal_deg == 180);
  CHECK(findDirection(p, "abduction")->inPlane(-10));
  const auto adduction = findDirection(p, "adduction").value();
  CHECK(adduction.normal_deg == 45);
  CHECK(adduction.inPlane(180));  // the interval wraps past ±180°
  CHECK(adduction.inPlane(-170));
  CHECK(adduction.inPlane(135));
  CHECK_FALSE(adduction.inPlane(-135));
  CHECK_FALSE(adduction.inPlane(std::nan("")));
  const auto rotation = findDirection(p, "external_rotation").value();
  CHECK(rotation.plane_angle == -1);
  CHECK(rotation.angle == 2);
  CHECK(rotation.sign == -1);
  CHECK(rotation.normal_deg == 90);
  // every other joint's normal is its angle's
  const auto knee = findDirection(jointPreset(Joint::Knee, Side::Right), "flexion").value();
  CHECK(knee.normal_deg == 135);
  CHECK(knee.plane_angle == -1);
}

TEST_CASE("no % of normal for a row that has no normal range") {
  const JointPreset shoulder = jointPreset(Joint::Shoulder, Side::Right, AngleMode::Isb);
  REQUIRE(shoulder.angles[0].column == "plane_of_elevation_deg");
  CHECK_FALSE(hasNormalRange(shoulder, 0));  // where the arm is raised, not how far
  CHECK(hasNormalRange(shoulder, 1));        // elevation
  CHECK(hasNormalRange(shoulder, 2));        // axial rotation
  const JointPreset elbow = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  CHECK(hasNormalRange(elbow, 0));        // flexion/extension
  CHECK_FALSE(hasNormalRange(elbow, 1));  // the carrying angle: no clinical norm
  CHECK(hasNormalRange(elbow, 2));        // pronation/supination
}

TEST_CASE("the primary angle: the ISB shoulder's elevation, the sagittal angle elsewhere") {
  const JointPreset shoulder = jointPreset(Joint::Shoulder, Side::Right, AngleMode::Isb);
  CHECK(primaryAngle(shoulder) == 1);  // not the plane of elevation
  for (Joint j : allJoints()) {
    CAPTURE(static_cast<int>(j));
    const JointPreset p = jointPreset(j, Side::Left, AngleMode::Isb);
    const int k = primaryAngle(p);
    CHECK(hasNormalRange(p, k));
    if (j != Joint::Shoulder)
      CHECK(p.angles[static_cast<std::size_t>(k)].name.find("flexion") != std::string::npos);
  }
}
