// Tests core/grading/cn2016_tables.cpp against docs/clinical-rom.md's C.7 tables
// (docs/clinical-rom.md §1), written out again here: every band edge of every direction, the loss
// matrix, the hip's uncertain rows, the band labels.
#include "core/grading/cn2016_tables.h"

#include <string>
#include <vector>

#include <climits>
#include <doctest/doctest.h>

using namespace romscope;
using namespace romscope::cn2016;

namespace {

struct Expected {
  Joint joint;
  const char* direction;
  std::vector<int> lower;  // the lower edge of each band but the last, best first
  std::vector<int> m5;     // the M5 loss of each band
};

const std::vector<int> kNineM5 = {0, 10, 20, 30, 40, 50, 60, 70, 80};
const std::vector<int> kFiveM5 = {0, 20, 40, 60, 80};

const std::vector<Expected>& expected() {
  static const std::vector<Expected> e = {
      {Joint::Shoulder, "flexion", {171, 151, 131, 111, 91, 71, 51, 31}, kNineM5},
      {Joint::Shoulder, "abduction", {171, 151, 131, 111, 91, 71, 51, 31}, kNineM5},
      {Joint::Shoulder, "extension", {41, 31, 21, 11}, kFiveM5},
      {Joint::Shoulder, "adduction", {41, 31, 21, 11}, kFiveM5},
      {Joint::Shoulder, "internal_rotation", {81, 71, 61, 51, 41, 31, 21, 11}, kNineM5},
      {Joint::Shoulder, "external_rotation", {81, 71, 61, 51, 41, 31, 21, 11}, kNineM5},
      {Joint::Elbow, "flexion", {41, 36, 31, 26, 21, 16, 11, 6}, kNineM5},
      {Joint::Elbow, "extension", {81, 71, 61, 51, 41, 31, 21, 11}, kNineM5},
      {Joint::Wrist, "flexion", {61, 51, 41, 31, 26, 21, 16, 11}, kNineM5},
      {Joint::Wrist, "extension", {61, 51, 41, 31, 26, 21, 16, 11}, kNineM5},
      {Joint::Wrist, "radial_deviation", {21, 16, 11, 6}, kFiveM5},
      {Joint::Wrist, "ulnar_deviation", {41, 31, 21, 11}, kFiveM5},
      {Joint::Hip, "flexion", {121, 106, 91, 76, 61, 46, 31, 16}, kNineM5},
      {Joint::Hip, "extension", {11, 6, 1}, {0, 20, 50, 80}},
      {Joint::Hip, "abduction", {41, 31, 21, 11}, kFiveM5},
      {Joint::Hip, "adduction", {16, 11, 6, 1}, kFiveM5},
      {Joint::Hip, "internal_rotation", {41, 31, 21, 11}, kFiveM5},
      {Joint::Hip, "external_rotation", {41, 31, 21, 11}, kFiveM5},
      {Joint::Knee, "flexion", {130, 116, 101, 86, 71, 61, 46, 31}, kNineM5},
      {Joint::Knee, "extension", {-5, -10, -20, -25, -30, -35, -40, -45}, kNineM5},
      {Joint::Ankle, "dorsiflexion", {16, 11, 6, 1}, kFiveM5},
      {Joint::Ankle, "plantarflexion", {41, 31, 21, 11}, kFiveM5},
  };
  return e;
}

const DirectionTable& table(Joint joint, const char* direction) {
  const JointTable* jt = jointTable(joint);
  REQUIRE(jt != nullptr);
  const DirectionTable* d = directionTable(*jt, direction);
  REQUIRE(d != nullptr);
  return *d;
}

}  // namespace

TEST_CASE("every band edge of every C.7 table: the edge is in the better band, one below not") {
  for (const Expected& e : expected()) {
    CAPTURE(jointName(e.joint));
    CAPTURE(e.direction);
    const DirectionTable& t = table(e.joint, e.direction);
    REQUIRE(t.bands.size() == e.m5.size());
    for (std::size_t k = 0; k < e.lower.size(); ++k) {
      const int edge = e.lower[k];
      CAPTURE(edge);
      CHECK(bandIndex(t, edge) == static_cast<int>(k));
      CHECK(bandIndex(t, edge + 1) == static_cast<int>(k));  // inside, or the best band
      CHECK(bandIndex(t, edge - 1) == static_cast<int>(k + 1));
    }
    CHECK(bandIndex(t, INT_MIN / 2) == static_cast<int>(e.m5.size()) - 1);
    CHECK(bandIndex(t, 10000) == 0);
    for (std::size_t k = 0; k < e.m5.size(); ++k) {
      CHECK(t.bands[k].loss_pct[4] == e.m5[k]);
      CHECK(t.bands[k].loss_pct[0] == 100);  // ≤M1 loses everything
    }
  }
}

TEST_CASE("every graded direction of the six joints has a table, neck and waist none") {
  std::size_t count = 0;
  for (Joint j : allJoints()) {
    const JointTable* jt = jointTable(j);
    if (j == Joint::Neck || j == Joint::Waist) {
      CHECK(jt == nullptr);
      continue;
    }
    REQUIRE(jt != nullptr);
    count += jt->directions.size();
    for (const DirectionTable& d : jt->directions)
      CHECK(directionTable(*jt, d.opposite) != nullptr);  // the axis's other direction exists
  }
  CHECK(count == expected().size());
  CHECK(jointTable(Joint::Knee)->sum_capped);
  CHECK_FALSE(jointTable(Joint::Shoulder)->sum_capped);
}

TEST_CASE("the loss matrix: a 9-band table has all nine rows, a 5-band table rows 1, 3, 5, 7, 9") {
  using R = std::array<int, 5>;
  const DirectionTable& nine = table(Joint::Shoulder, "flexion");
  const std::vector<R> rows = {{100, 75, 50, 25, 0},  {100, 77, 55, 32, 10}, {100, 80, 60, 40, 20},
                               {100, 82, 65, 47, 30}, {100, 85, 70, 55, 40}, {100, 87, 75, 62, 50},
                               {100, 90, 80, 70, 60}, {100, 92, 85, 77, 70}, {100, 95, 90, 85, 80}};
  for (std::size_t k = 0; k < 9; ++k) CHECK(nine.bands[k].loss_pct == rows[k]);
  const DirectionTable& five = table(Joint::Ankle, "dorsiflexion");
  for (std::size_t k = 0; k < 5; ++k) CHECK(five.bands[k].loss_pct == rows[2 * k]);
  CHECK(muscleColumn(0) == 0);
  CHECK(muscleColumn(1) == 0);
  CHECK(muscleColumn(3) == 2);
  CHECK(muscleColumn(5) == 4);
}

TEST_CASE("hip extension: the transcription's middle rows, flagged uncertain") {
  const DirectionTable& t = table(Joint::Hip, "extension");
  CHECK(t.bands[1].loss_pct == std::array<int, 5>{100, 85, 70, 55, 20});
  CHECK(t.bands[2].loss_pct == std::array<int, 5>{100, 90, 80, 70, 50});
  CHECK_FALSE(t.bands[1].uncertain.empty());
  CHECK_FALSE(t.bands[2].uncertain.empty());
  CHECK(t.bands[0].uncertain.empty());
  CHECK(t.bands[3].uncertain.empty());
  for (const Expected& e : expected())
    if (!(e.joint == Joint::Hip && std::string(e.direction) == "extension"))
      for (const Band& b : table(e.joint, e.direction).bands) CHECK(b.uncertain.empty());
}

TEST_CASE("band labels read like the standard's") {
  const DirectionTable& sf = table(Joint::Shoulder, "flexion");
  CHECK(bandRange(sf, 0) == "≥171");
  CHECK(bandRange(sf, 1) == "151–170");
  CHECK(bandRange(sf, 8) == "≤30");
  CHECK(bandRange(table(Joint::Hip, "adduction"), 4) == "≤0");
  CHECK(bandRange(table(Joint::Hip, "extension"), 2) == "1–5");
  CHECK(bandRange(table(Joint::Knee, "extension"), 0) == "≥-5");
  CHECK(bandRange(table(Joint::Knee, "extension"), 2) == "-20…-11");
  CHECK(bandRange(table(Joint::Knee, "extension"), 8) == "≤-46");
  CHECK(bandRange(table(Joint::Knee, "flexion"), 1) == "116–129");
}
