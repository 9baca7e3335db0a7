// Tests core/grading/aaos.cpp: % of normal against the joint catalogue's ranges, the one-side arc
// of note (2), the elbow's and knee's extension deficits, partial requests.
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

TEST_CASE("aaos: note (2)'s arc, the elbow from 0°, extension deficits") {
  const AaosResult w = aaos(Joint::Wrist, {{"flexion", 50}, {"extension", -10}});
  CHECK(w.directions[0].rom_deg == 40);
  CHECK(*w.directions[0].percent_of_normal == 50);  // of 80
  CHECK(w.directions[1].rom_deg == 0);
  CHECK(*w.directions[1].percent_of_normal == 0);
  const AaosResult e = aaos(Joint::Elbow, {{"flexion", 135}, {"extension", 15}});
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
  CHECK_THROWS_AS(aaos(Joint::Neck, {{"flexion", 5}}), GradeError);
}
