// Tests core/exam/direction.cpp: the clinical directions of every joint and the ROM in a
// direction, including the standard's motion confined to one side of neutral.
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

TEST_CASE("directionRom: from neutral, and the standard's motion confined to one side") {
  const Direction flexion = direction(Joint::Wrist, "flexion");
  const Direction extension = direction(Joint::Wrist, "extension");
  // through neutral: each direction from 0
  DirectionRom r = directionRom(flexion, -60, 70);
  CHECK(r.rom_deg == doctest::Approx(70));
  CHECK_FALSE(r.confined);
  r = directionRom(extension, -60, 70);
  CHECK(r.rom_deg == doctest::Approx(60));
  CHECK_FALSE(r.confined);
  // CN-2016 C.7 note 2: a wrist moving between 10° and 50° of flexion has 40° of flexion and no
  // extension
  r = directionRom(flexion, 10, 50);
  CHECK(r.rom_deg == doctest::Approx(40));
  CHECK_FALSE(r.confined);
  r = directionRom(extension, 10, 50);
  CHECK(r.rom_deg == 0);
  CHECK(r.confined);
  // the mirror image: between 15° and 45° of extension
  r = directionRom(extension, -45, -15);
  CHECK(r.rom_deg == doctest::Approx(30));
  CHECK_FALSE(r.confined);
  r = directionRom(flexion, -45, -15);
  CHECK(r.rom_deg == 0);
  CHECK(r.confined);
  // a joint that never moved reaches neither side, and is confined to neither
  r = directionRom(extension, 0, 0);
  CHECK(r.rom_deg == 0);
  CHECK_FALSE(r.confined);
  // from neutral into flexion only: extension never reached
  r = directionRom(extension, 0, 30);
  CHECK(r.rom_deg == 0);
  CHECK(r.confined);
  r = directionRom(flexion, 0, 30);
  CHECK(r.rom_deg == doctest::Approx(30));
  CHECK_FALSE(r.confined);
  // no extent (no valid frame)
  r = directionRom(flexion, RomExtent{}.min_deg, RomExtent{}.max_deg);
  CHECK(r.rom_deg == 0);
  CHECK_FALSE(r.confined);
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
