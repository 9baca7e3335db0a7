// Tests core/grading/aaos.cpp: % of normal against the joint catalogue's ranges, the one-side arc
// of note (2), the elbow's and knee's extension deficits, partial requests.
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/grading/grade.h"

using namespace romscope;

namespace {

AaosResult aaos(Joint joint, DegreesByDirection rom,
                std::optional<DegreesByDirection> contralateral = std::nullopt) {
  GradeRequest r;
  r.standard = Standard::Aaos;
  r.joint = joint;
  r.injured.rom_deg = std::move(rom);
  if (contralateral) {
    r.contralateral = SideReadings{};
    r.contralateral->rom_deg = *contralateral;
  }
  return gradeAaos(r);
}

}  // namespace

TEST_CASE("% of the catalogue's normal range per direction") {
  const AaosResult s = aaos(
      Joint::Shoulder,
      {{"flexion", 90}, {"abduction", 90}, {"internal_rotation", 35}, {"external_rotation", 45}});
  REQUIRE(s.directions.size() == 4);  // only those given, in the contract's order
  CHECK(s.directions[0].direction == "flexion");
  CHECK(s.directions[0].normal_deg == 180);
  CHECK(*s.directions[0].percent_of_normal == 50);
  CHECK(s.directions[1].direction == "abduction");
  CHECK(*s.directions[1].percent_of_normal == 50);
  CHECK(*s.directions[2].percent_of_normal == 50);  // of 70
  CHECK(*s.directions[3].percent_of_normal == 50);  // of 90
  const AaosResult a = aaos(Joint::Ankle, {{"dorsiflexion", 10}, {"plantarflexion", 25}});
  CHECK(*a.directions[0].percent_of_normal == 50);
  CHECK(*a.directions[1].percent_of_normal == 50);
}

TEST_CASE("aaos: the end position from neutral (no note (2)), the elbow from 0°, deficits") {
  const AaosResult w = aaos(Joint::Wrist, {{"flexion", 50}, {"extension", -10}});
  CHECK(w.directions[0].rom_deg == 50);
  CHECK(*w.directions[0].percent_of_normal == 62.5);  // of 80
  CHECK(w.directions[1].rom_deg == 0);
  CHECK(*w.directions[1].percent_of_normal == 0);
  const AaosResult e = aaos(Joint::Elbow, {{"flexion", 135}, {"extension", -15}});
  CHECK(*e.directions[0].percent_of_normal == 90);
  CHECK_FALSE(e.directions[1].percent_of_normal);
  CHECK(*e.directions[1].deficit_deg == 15);
  const AaosResult k = aaos(Joint::Knee, {{"flexion", 108}, {"extension", -10}},
                            DegreesByDirection{{"flexion", 135}, {"extension", 0}});
  CHECK(*k.directions[0].percent_of_normal == 80);
  CHECK(*k.directions[0].percent_of_contralateral == 80);
  CHECK(*k.directions[1].deficit_deg == 10);
  CHECK_FALSE(k.directions[1].percent_of_contralateral);
  CHECK_THROWS_AS(aaos(Joint::Knee, {{"rotation", 5}}), GradeError);
  CHECK_THROWS_AS(aaos(Joint::Elbow, {{"varus", 5}}), GradeError);  // no norm
}

TEST_CASE("aaos grades forearm rotation, and the neck and waist, against their normals") {
  const AaosResult e = aaos(Joint::Elbow, {{"flexion", 135}, {"pronation", 60}, {"supination", 40}},
                            DegreesByDirection{{"pronation", 80}});
  REQUIRE(e.directions.size() == 3);
  CHECK(e.directions[1].direction == "pronation");
  CHECK(e.directions[1].normal_deg == 80);
  CHECK(*e.directions[1].percent_of_normal == 75);
  CHECK(*e.directions[1].percent_of_contralateral == 75);
  CHECK(e.directions[2].direction == "supination");
  CHECK(*e.directions[2].percent_of_normal == 50);
  CHECK_FALSE(e.directions[2].source.empty());
  CHECK(aaosDirections(Joint::Elbow) ==
        std::vector<std::string>{"flexion", "extension", "pronation", "supination"});
  const AaosResult n = aaos(Joint::Neck, {{"flexion", 22.5}});
  CHECK(*n.directions[0].percent_of_normal == 50);  // of 45
}

TEST_CASE("aaos: an uncertain reading is marked and noted once") {
  GradeRequest r;
  r.standard = Standard::Aaos;
  r.joint = Joint::Elbow;
  r.injured.rom_deg = {{"flexion", 135}, {"extension", 0}};
  r.injured.uncertain_reading = {{"flexion", "why"}, {"extension", "why"}};
  const AaosResult a = gradeAaos(r);
  CHECK(a.directions[0].uncertain_reading == "why");
  CHECK(a.notes == std::vector<std::string>{"why"});
}
