// Tests core/grading/grade.cpp: C.7 through the grading API — each table read at and around its
// band edges from ordinary clinical readings, the divisors, the knee rule, note (2) with the
// standard's wrist example, note (3), the elbow's 90° zero, the borderline flag, the clauses and
// the refusals.
#include "core/grading/grade.h"

#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/grading/cn2016_tables.h"

using namespace romscope;

namespace {

// Readings at full function, so that only the direction under test loses anything.
SideReadings fullFunction(Joint joint) {
  SideReadings s;
  switch (joint) {
    case Joint::Shoulder:
      s.rom_deg = {{"flexion", 180},  {"extension", 60},         {"abduction", 180},
                   {"adduction", 45}, {"internal_rotation", 90}, {"external_rotation", 90}};
      break;
    case Joint::Elbow:
      s.rom_deg = {{"flexion", 145}, {"extension", 0}};
      break;
    case Joint::Wrist:
      s.rom_deg = {
          {"flexion", 75}, {"extension", 70}, {"radial_deviation", 25}, {"ulnar_deviation", 45}};
      break;
    case Joint::Hip:
      s.rom_deg = {{"flexion", 130},  {"extension", 20},         {"abduction", 45},
                   {"adduction", 30}, {"internal_rotation", 45}, {"external_rotation", 45}};
      break;
    case Joint::Knee:
      s.rom_deg = {{"flexion", 140}, {"extension", 0}};
      break;
    case Joint::Ankle:
      s.rom_deg = {{"dorsiflexion", 20}, {"plantarflexion", 50}};
      break;
    default:
      break;
  }
  return s;
}

GradeRequest request(Joint joint) {
  GradeRequest r;
  r.joint = joint;
  r.injured = fullFunction(joint);
  return r;
}

const DirectionGrade& direction(const GradeResult& r, const std::string& slug) {
  for (const DirectionGrade& d : r.injured.directions)
    if (d.direction == slug) return d;
  FAIL("no direction " << slug);
  return r.injured.directions.front();
}

// The reading that puts the table's ROM at table_deg (the elbow's tables start at 90°).
double readingFor(Joint joint, const std::string& slug, double table_deg) {
  if (joint != Joint::Elbow) return table_deg;
  return slug == "flexion" ? 90 + table_deg : table_deg - 90;  // extension: −(least flexion)
}

const DirectionGrade& graded(GradeResult* keep, Joint joint, const std::string& slug,
                             double table_deg, int muscle = 5) {
  GradeRequest r = request(joint);
  r.injured.rom_deg[slug] = readingFor(joint, slug, table_deg);
  r.injured.muscle[slug] = muscle;
  *keep = gradeCn2016(r);
  return direction(*keep, slug);
}

}  // namespace

TEST_CASE("every table is read at and around each band edge from clinical readings") {
  for (Joint joint :
       {Joint::Shoulder, Joint::Elbow, Joint::Wrist, Joint::Hip, Joint::Knee, Joint::Ankle}) {
    const cn2016::JointTable& jt = *cn2016::jointTable(joint);
    for (const cn2016::DirectionTable& t : jt.directions) {
      const std::string slug(t.direction);
      CAPTURE(jointName(joint));
      CAPTURE(slug);
      for (std::size_t k = 0; k + 1 < t.bands.size(); ++k) {
        const int edge = t.bands[k].lower_deg;
        CAPTURE(edge);
        GradeResult keep;
        for (int muscle : {5, 4, 3, 2, 1}) {
          const int column = cn2016::muscleColumn(muscle);
          CHECK(graded(&keep, joint, slug, edge, muscle).loss_pct == t.bands[k].loss_pct[column]);
          CHECK(graded(&keep, joint, slug, edge - 1, muscle).loss_pct ==
                t.bands[k + 1].loss_pct[column]);
        }
        CHECK(graded(&keep, joint, slug, edge).band == static_cast<int>(k) + 1);
        CHECK(graded(&keep, joint, slug, edge - 1).band == static_cast<int>(k) + 2);
        // half up: 0.5 below the edge is the edge; just under it is not
        CHECK(graded(&keep, joint, slug, edge - 0.5).band == static_cast<int>(k) + 1);
        CHECK(graded(&keep, joint, slug, edge - 0.51).band == static_cast<int>(k) + 2);
      }
    }
  }
}

TEST_CASE("the full-function readings lose nothing, and the divisors are the joint's directions") {
  const std::vector<std::pair<Joint, double>> divisors = {{Joint::Shoulder, 6},
                                                          {Joint::Elbow, 2},
                                                          {Joint::Wrist, 4},
                                                          {Joint::Hip, 6},
                                                          {Joint::Ankle, 2}};
  for (const auto& entry : divisors) {
    const Joint joint = entry.first;
    CAPTURE(jointName(joint));
    GradeRequest r = request(joint);
    CHECK(gradeCn2016(r).injured.joint_loss_pct == 0);
    // one direction at ≤M1 (100 %), the rest at full function
    const std::string first = gradedDirections(joint).front();
    r.injured.muscle[first] = 1;
    const GradeResult g = gradeCn2016(r);
    CHECK(g.injured.directions.size() == static_cast<std::size_t>(entry.second));
    CHECK(g.injured.joint_loss_pct == doctest::Approx(100.0 / entry.second));
  }
  // shoulder: 10 + 20 + 60 over six
  GradeRequest s = request(Joint::Shoulder);
  s.injured.rom_deg["flexion"] = 160;           // 151–170: 10 %
  s.injured.rom_deg["extension"] = 25;          // 21–30: 40 %
  s.injured.rom_deg["internal_rotation"] = 25;  // 21–30: 60 %
  CHECK(gradeCn2016(s).injured.joint_loss_pct == doctest::Approx(110.0 / 6));
}

TEST_CASE("knee: flexion loss + extension loss, at most 100 %") {
  GradeRequest r = request(Joint::Knee);
  r.injured.rom_deg = {{"flexion", 100}, {"extension", -15}};  // 86–100: 30 %; -20…-11: 20 %
  GradeResult g = gradeCn2016(r);
  CHECK(direction(g, "flexion").loss_pct == 30);
  CHECK(direction(g, "extension").loss_pct == 20);
  CHECK(g.injured.joint_loss_pct == 50);                      // the sum, not the mean
  r.injured.rom_deg = {{"flexion", 40}, {"extension", -30}};  // 31–45: 70 %; -30…-26: 40 %
  CHECK(gradeCn2016(r).injured.joint_loss_pct == 100);
  r.injured.rom_deg = {{"flexion", 130}, {"extension", -5}};
  CHECK(gradeCn2016(r).injured.joint_loss_pct == 0);
  r.injured.rom_deg = {{"flexion", 130}, {"extension", 5}};  // hyperextension: full
  CHECK(gradeCn2016(r).injured.joint_loss_pct == 0);
  // a knee held between 30° and 60°: its deficit, not note (2)
  r.injured.rom_deg = {{"flexion", 60}, {"extension", -30}};
  g = gradeCn2016(r);
  CHECK_FALSE(direction(g, "extension").confined);
  CHECK(direction(g, "extension").loss_pct == 40);
  CHECK(direction(g, "flexion").loss_pct == 60);
}

TEST_CASE("note (2): the standard's wrist between 10° and 50° of palmar flexion") {
  GradeRequest r = request(Joint::Wrist);
  r.injured.rom_deg["flexion"] = 50;
  r.injured.rom_deg["extension"] = -10;  // never reached neutral: stopped 10° into flexion
  const GradeResult g = gradeCn2016(r);
  const DirectionGrade& flexion = direction(g, "flexion");
  CHECK(flexion.rom_deg == 40);  // palmar flexion counted as 40°
  CHECK(flexion.band_range == "31–40");
  CHECK(flexion.loss_pct == 30);  // 30 %
  const DirectionGrade& extension = direction(g, "extension");
  CHECK(extension.confined);
  CHECK(extension.band == 0);
  CHECK(extension.loss_pct == 100);  // dorsiflexion 100 %
  CHECK(g.injured.joint_loss_pct == doctest::Approx(32.5));
  // reaching neutral exactly is a reading of 0°, which the table has a band for
  r.injured.rom_deg["extension"] = 0;
  CHECK(direction(gradeCn2016(r), "extension").loss_pct == 80);
  CHECK_FALSE(direction(gradeCn2016(r), "extension").confined);
  // both sides of an axis confined is no motion at all
  r.injured.rom_deg["flexion"] = -20;
  r.injured.rom_deg["extension"] = -10;
  CHECK_THROWS_AS(gradeCn2016(r), GradeError);
}

TEST_CASE("note (3): the contralateral joint's loss is subtracted, not below zero") {
  GradeRequest r = request(Joint::Ankle);
  r.injured.rom_deg = {{"dorsiflexion", 5}, {"plantarflexion", 25}};  // 60 % and 40 %
  r.contralateral = fullFunction(Joint::Ankle);
  r.contralateral->rom_deg["plantarflexion"] = 35;  // 20 %
  GradeResult g = gradeCn2016(r);
  CHECK(g.injured.joint_loss_pct == 50);
  REQUIRE(g.contralateral);
  CHECK(g.contralateral->joint_loss_pct == 10);
  CHECK(g.net_loss_pct == 40);
  // a contralateral joint worse than the injured one: 0, never negative
  r.contralateral->rom_deg = {{"dorsiflexion", 0}, {"plantarflexion", 5}};
  g = gradeCn2016(r);
  CHECK(g.contralateral->joint_loss_pct == 80);
  CHECK(g.net_loss_pct == 0);
  // the contralateral side's muscle grades are its own
  r.contralateral = fullFunction(Joint::Ankle);
  r.contralateral->muscle["dorsiflexion"] = 4;  // band 1 at M4: 25 %
  CHECK(gradeCn2016(r).contralateral->joint_loss_pct == 12.5);
  // without one: net = the joint's loss
  r.contralateral.reset();
  CHECK(gradeCn2016(r).net_loss_pct == 50);
}

TEST_CASE("elbow: clinical readings are read from the table's 90° zero") {
  GradeRequest r = request(Joint::Elbow);
  r.injured.rom_deg = {{"flexion", 130}, {"extension", -20}};  // 40 above 90°, 70 below it
  GradeResult g = gradeCn2016(r);
  CHECK(direction(g, "flexion").rom_deg == 40);
  CHECK(direction(g, "flexion").band_range == "36–40");
  CHECK(direction(g, "flexion").loss_pct == 10);
  CHECK(direction(g, "extension").rom_deg == 70);
  CHECK(direction(g, "extension").band_range == "61–70");
  CHECK(direction(g, "extension").loss_pct == 20);
  CHECK(g.injured.joint_loss_pct == 15);
  // full: 131° of flexion, full extension or hyperextension
  r.injured.rom_deg = {{"flexion", 131}, {"extension", 0}};
  CHECK(gradeCn2016(r).injured.joint_loss_pct == 0);
  r.injured.rom_deg = {{"flexion", 131}, {"extension", 10}};  // 10° of hyperextension
  CHECK(gradeCn2016(r).injured.joint_loss_pct == 0);
  // flexion that never passes 90°: note (2) about the table's zero, flagged as a choice
  r.injured.rom_deg = {{"flexion", 80}, {"extension", 0}};
  g = gradeCn2016(r);
  CHECK(direction(g, "flexion").confined);
  CHECK(direction(g, "flexion").loss_pct == 100);
  CHECK(direction(g, "extension").rom_deg == 80);  // the arc from 80° to 0°
  CHECK(direction(g, "extension").loss_pct == 10);
  CHECK(g.notes.size() == 1);
  // an elbow held between 100° and 120°: 20° of flexion above its 90°, extension lost
  r.injured.rom_deg = {{"flexion", 120}, {"extension", -100}};
  g = gradeCn2016(r);
  CHECK(direction(g, "flexion").rom_deg == 20);
  CHECK(direction(g, "flexion").loss_pct == 50);
  CHECK(direction(g, "extension").loss_pct == 100);
  r.injured.rom_deg = {{"flexion", 60}, {"extension", -70}};
  CHECK_THROWS_AS(gradeCn2016(r), GradeError);
}

TEST_CASE("borderline: ±2 SD across a band edge, with the loss on either side of it") {
  GradeRequest r = request(Joint::Wrist);
  r.injured.rom_deg["flexion"] = 40;  // 31–40: 30 %, the edge to 41–50 (20 %) at 40.5
  r.injured.sd_deg["flexion"] = 1.0;
  GradeResult g = gradeCn2016(r);
  const DirectionGrade& f = direction(g, "flexion");
  REQUIRE(f.borderline);
  CHECK(f.borderline->low_deg == 38);
  CHECK(f.borderline->high_deg == 42);
  CHECK(f.borderline->edge_deg == 40.5);
  CHECK(f.borderline->loss_below_pct == 30);
  CHECK(f.borderline->loss_above_pct == 20);
  CHECK(f.borderline->loss_min_pct == 20);
  CHECK(f.borderline->loss_max_pct == 30);
  CHECK(f.loss_pct == 30);  // the flag does not change the grade
  // an interval inside one band is not borderline
  r.injured.sd_deg["flexion"] = 0.2;
  CHECK_FALSE(direction(gradeCn2016(r), "flexion").borderline);
  r.injured.rom_deg["flexion"] = 35;
  r.injured.sd_deg["flexion"] = 2;
  CHECK_FALSE(direction(gradeCn2016(r), "flexion").borderline);
  // wide enough to cross two edges: the nearer one is named, the range spans both
  r.injured.sd_deg["flexion"] = 3;  // 29–41: edges at 30.5 and 40.5
  g = gradeCn2016(r);
  REQUIRE(direction(g, "flexion").borderline);
  CHECK(direction(g, "flexion").borderline->edge_deg == 30.5);
  CHECK(direction(g, "flexion").borderline->loss_below_pct == 40);
  CHECK(direction(g, "flexion").borderline->loss_above_pct == 30);
  CHECK(direction(g, "flexion").borderline->loss_min_pct == 20);
  CHECK(direction(g, "flexion").borderline->loss_max_pct == 40);
  // the ankle's 15°/16°: one degree moves the joint by 10 points
  GradeRequest a = request(Joint::Ankle);
  a.injured.rom_deg["dorsiflexion"] = 15.6;
  a.injured.sd_deg["dorsiflexion"] = 0.5;
  const GradeResult ankle = gradeCn2016(a);  // held: direction() refers into it
  const DirectionGrade& df = direction(ankle, "dorsiflexion");
  CHECK(df.loss_pct == 0);
  REQUIRE(df.borderline);
  CHECK(df.borderline->loss_below_pct == 20);
  CHECK(df.borderline->loss_above_pct == 0);
  // no SD, no check
  a.injured.sd_deg.clear();
  CHECK_FALSE(direction(gradeCn2016(a), "dorsiflexion").borderline);
  // across note (2)'s zero: confined (100 %) on one side, the last band on the other
  GradeRequest w = request(Joint::Wrist);
  w.injured.rom_deg["extension"] = 0;
  w.injured.sd_deg["extension"] = 1;
  const GradeResult wrist = gradeCn2016(w);
  const DirectionGrade& e = direction(wrist, "extension");
  REQUIRE(e.borderline);
  CHECK(e.borderline->edge_deg == -0.5);
  CHECK(e.borderline->loss_below_pct == 100);
  CHECK(e.borderline->loss_above_pct == 80);
}

TEST_CASE("clauses reached by the net loss: ankle and the other joints apart, boundary included") {
  auto ids = [](Joint joint, double loss) {
    std::vector<std::string> out;
    for (const Clause& c : cn2016Clauses(joint, loss)) out.push_back(c.id);
    return out;
  };
  using V = std::vector<std::string>;
  CHECK(ids(Joint::Elbow, 24.99).empty());
  CHECK(ids(Joint::Elbow, 25) == V{"5.10.6-11"});
  CHECK(ids(Joint::Knee, 50) == V{"5.9.6-9", "5.10.6-11"});
  CHECK(ids(Joint::Shoulder, 80) == V{"5.8.6-8", "5.9.6-9", "5.10.6-11"});
  CHECK(ids(Joint::Ankle, 49).empty());
  CHECK(ids(Joint::Ankle, 50) == V{"5.10.6-12"});
  CHECK(ids(Joint::Ankle, 100) == V{"5.9.6-10", "5.10.6-12"});
  CHECK(cn2016Clauses(Joint::Shoulder, 80).front().grade == 8);
  // from a result: the net loss decides
  GradeRequest r = request(Joint::Elbow);
  r.injured.muscle["flexion"] = 1;  // 50 %
  CHECK(gradeCn2016(r).clauses.size() == 2);
  r.contralateral = fullFunction(Joint::Elbow);
  r.contralateral->muscle["extension"] = 3;  // 25 %: net 25 %
  const GradeResult g = gradeCn2016(r);
  CHECK(g.net_loss_pct == 25);
  REQUIRE(g.clauses.size() == 1);
  CHECK(g.clauses[0].id == "5.10.6-11");
  // each clause in both languages (the Chinese report prints text_zh)
  for (Joint j : {Joint::Shoulder, Joint::Ankle})
    for (const Clause& c : cn2016Clauses(j, 100)) {
      CAPTURE(c.id);
      CHECK(c.text_zh.find("功能丧失 ≥ " + std::to_string(static_cast<int>(c.threshold_pct)) +
                           " %") != std::string::npos);
      CHECK(c.text_zh.find(j == Joint::Ankle ? "踝关节" : "除踝关节外") != std::string::npos);
    }
}

TEST_CASE("the notes of uncertain choices have a Chinese text; other text passes through") {
  CHECK(noteInChinese(cn2016::kHipExtensionChoice).find("髋关节后伸") == 0);
  CHECK(noteInChinese(cn2016::kElbowNote2).find("肘关节") == 0);
  CHECK(noteInChinese("something else") == "something else");
}

TEST_CASE("hip extension's uncertain rows are flagged in the result") {
  GradeRequest r = request(Joint::Hip);
  r.injured.rom_deg["extension"] = 8;  // 6–10
  GradeResult g = gradeCn2016(r);
  CHECK(direction(g, "extension").loss_pct == 20);
  CHECK_FALSE(direction(g, "extension").uncertain.empty());
  REQUIRE(g.notes.size() == 1);
  CHECK(g.notes[0].find("hip extension") != std::string::npos);
  r.injured.rom_deg["extension"] = 3;  // 1–5
  CHECK(direction(gradeCn2016(r), "extension").loss_pct == 50);
  r.injured.rom_deg["extension"] = 12;
  g = gradeCn2016(r);
  CHECK(direction(g, "extension").uncertain.empty());
  CHECK(g.notes.empty());
}

TEST_CASE("requests that cannot be graded say why") {
  auto message = [](const GradeRequest& r) {
    try {
      gradeCn2016(r);
    } catch (const GradeError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GradeRequest r = request(Joint::Wrist);
  r.injured.rom_deg["pronation"] = 80;
  CHECK(message(r).find("pronation") != std::string::npos);
  r = request(Joint::Wrist);
  r.injured.rom_deg.erase("ulnar_deviation");
  CHECK(message(r).find("missing ulnar_deviation") != std::string::npos);
  r = request(Joint::Wrist);
  r.injured.muscle["flexion"] = 6;
  CHECK(message(r).find("M0–M5") != std::string::npos);
  r = request(Joint::Wrist);
  r.injured.sd_deg["flexion"] = -1;
  CHECK(message(r).find("SD") != std::string::npos);
  r = request(Joint::Wrist);
  r.contralateral = SideReadings{};
  CHECK(message(r).find("contralateral") != std::string::npos);
  r = request(Joint::Wrist);
  r.joint = Joint::Neck;
  CHECK(message(r).find("neck") != std::string::npos);
  CHECK(gradedDirections(Joint::Waist).empty());
  CHECK(gradedDirections(Joint::Knee) == std::vector<std::string>{"flexion", "extension"});
  CHECK(parseStandard("CN2016") == Standard::Cn2016);
  CHECK(parseStandard("aaos") == Standard::Aaos);
  CHECK_FALSE(parseStandard("ama"));
}
