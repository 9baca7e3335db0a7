// Tests core/grading/exam_grading.cpp: a stored exam's passive trials as a grade request — the
// best trial per direction, readings from a trial's extent whatever the direction's sign, the
// elbow's and knee's extension, the contralateral side, what is missing.
#include "core/grading/exam_grading.h"

#include <string>

#include <doctest/doctest.h>

#include "core/exam/direction.h"
#include "core/exam/trial_trace.h"

using namespace romscope;

namespace {

Measurement trial(Side side, const std::string& direction, double min_deg, double max_deg,
                  double rom_deg, bool confined, ExamMode mode = ExamMode::Passive) {
  Measurement m;
  m.side = side;
  m.direction = direction;
  m.mode = mode;
  m.min_deg = min_deg;
  m.max_deg = max_deg;
  m.rom_deg = rom_deg;
  m.confined = confined;
  m.sd_deg = 0.4;
  return m;
}

ExamRecord elbowExam() {
  ExamRecord e;
  e.id = 5;
  e.joint = Joint::Elbow;
  e.side = Side::Right;
  e.protocol = Protocol::Bilateral;
  // right: 20°–125° over two trials of each, the better one kept; an active trial ignored
  e.measurements.push_back(trial(Side::Right, "flexion", 30, 118, 88, false));
  e.measurements.push_back(trial(Side::Right, "flexion", 25, 125, 100, false));
  e.measurements.back().muscle = 4;
  e.measurements.push_back(trial(Side::Right, "flexion", 0, 150, 150, false, ExamMode::Active));
  e.measurements.push_back(trial(Side::Right, "extension", 24, 110, 0, true));
  e.measurements.push_back(trial(Side::Right, "extension", 20, 100, 0, true));
  e.measurements.push_back(trial(Side::Right, "pronation", 0, 70, 70, false));  // not graded
  // left: full, with 3° of hyperextension
  e.measurements.push_back(trial(Side::Left, "flexion", -3, 145, 145, false));
  e.measurements.push_back(trial(Side::Left, "extension", -3, 140, 3, false));
  return e;
}

}  // namespace

TEST_CASE("a stored trial's reading, from exams saved before the reading was the end position") {
  const auto reading = [](const Measurement& m) { return measurementReading(Joint::Wrist, m).deg; };
  // wrist between 10° and 50° of flexion (flexion positive): flexion 50, extension -10
  CHECK(reading(trial(Side::Right, "flexion", 10, 50, 40, false)) == 50);
  CHECK(reading(trial(Side::Right, "extension", 10, 50, 0, true)) == -10);
  // the same motion with the angle's sign the other way round reads the same
  CHECK(reading(trial(Side::Right, "flexion", -50, -10, 40, false)) == 50);
  CHECK(reading(trial(Side::Right, "extension", -50, -10, 0, true)) == -10);
  // through neutral: the ROM itself
  CHECK(reading(trial(Side::Right, "abduction", -30, 80, 80, false)) == 80);
  CHECK(reading(trial(Side::Right, "adduction", -30, 80, 30, false)) == 30);
  CHECK(reading(trial(Side::Right, "extension", 0, 60, 0, true)) == 0);
}

TEST_CASE("the grading takes the reading the exam stored, for either sign") {
  const double extents[][2] = {{-30, 80}, {10, 50}, {-50, -10}, {0, 60}, {-60, 0}, {0, 0}, {5, 5}};
  for (int sign : {1, -1})
    for (const auto& extent : extents) {
      const Direction d{0, sign, "x", "x"};
      const DirectionReading r = directionReading(Joint::Wrist, d, extent[0], extent[1]);
      Measurement m = trial(Side::Right, "x", extent[0], extent[1], r.deg, r.confined);
      CAPTURE(sign);
      CAPTURE(extent[0]);
      CAPTURE(extent[1]);
      const double hi = sign > 0 ? extent[1] : -extent[0];
      CHECK(r.deg == doctest::Approx(hi));
      CHECK(measurementReading(Joint::Wrist, m).deg == doctest::Approx(hi));
    }
}

TEST_CASE("an exam's passive trials: best per direction, the other side contralateral") {
  const GradeRequest r = gradeRequestFromExam(elbowExam(), Standard::Cn2016);
  CHECK(r.joint == Joint::Elbow);
  CHECK(r.exam_id == 5);
  CHECK(r.injured_side == Side::Right);
  CHECK(r.injured.rom_deg.size() == 2);
  CHECK(r.injured.rom_deg.at("flexion") == 125);
  CHECK(r.injured.rom_deg.at("extension") == -20);  // 20° short of straight
  CHECK(r.injured.muscle.at("flexion") == 4);
  CHECK_FALSE(r.injured.muscle.count("extension"));
  CHECK(r.injured.sd_deg.at("flexion") == 0.4);
  REQUIRE(r.contralateral);
  CHECK(r.contralateral_side == Side::Left);
  CHECK(r.contralateral->rom_deg.at("extension") == 3);  // 3° of hyperextension
  const GradeResult g = gradeCn2016(r);
  CHECK(g.injured.directions[0].rom_deg == 35);  // 125 − 90
  CHECK(g.injured.directions[1].rom_deg == 70);  // 90 − 20
  CHECK(g.contralateral->joint_loss_pct == 0);
}

TEST_CASE("the knee's extension reading is its deficit") {
  ExamRecord e;
  e.joint = Joint::Knee;
  e.side = Side::Left;
  e.measurements.push_back(trial(Side::Left, "flexion", 12, 110, 98, false));
  e.measurements.push_back(trial(Side::Left, "extension", 12, 100, 0, true));
  const GradeRequest r = gradeRequestFromExam(e, Standard::Cn2016);
  CHECK(r.injured.rom_deg.at("extension") == -12);
  CHECK_FALSE(r.contralateral);  // unilateral
}

TEST_CASE("what an exam lacks is named") {
  ExamRecord e = elbowExam();
  std::erase_if(e.measurements, [](const Measurement& m) {
    return m.side == Side::Right && m.direction == "extension";
  });
  try {
    gradeRequestFromExam(e, Standard::Cn2016);
    FAIL("no error");
  } catch (const GradeError& err) {
    const std::string what = err.what();
    CHECK(what.find("right elbow") != std::string::npos);
    CHECK(what.find("extension") != std::string::npos);
  }
  // aaos grades what is there: flexion and forearm pronation
  CHECK(gradeRequestFromExam(e, Standard::Aaos).injured.rom_deg.size() == 2);
  CHECK(gradeRequestFromExam(e, Standard::Aaos).injured.rom_deg.count("pronation"));
  // a bilateral exam whose other side has no passive trial yet: no contralateral
  e = elbowExam();
  std::erase_if(e.measurements, [](const Measurement& m) { return m.side == Side::Left; });
  CHECK_FALSE(gradeRequestFromExam(e, Standard::Cn2016).contralateral);
  // the other side half done is an error for cn2016
  e = elbowExam();
  std::erase_if(e.measurements, [](const Measurement& m) {
    return m.side == Side::Left && m.direction == "flexion";
  });
  CHECK_THROWS_AS(gradeRequestFromExam(e, Standard::Cn2016), GradeError);
  e.joint = Joint::Neck;
  CHECK_THROWS_AS(gradeRequestFromExam(e, Standard::Cn2016), GradeError);
}

TEST_CASE("an uncalibrated trial whose carrying angle swung: its readings graded as uncertain") {
  ExamRecord e = elbowExam();
  e.protocol = Protocol::Unilateral;
  const JointPreset p = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  TraceBuilder b;
  b.reset(Side::Right, ExamMode::Passive, "2026-12-23T10:00:00Z");
  for (int i = 0; i <= 100; ++i) {
    std::array<double, 3> deg{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const std::string& name = p.angles[static_cast<std::size_t>(k)].name;
      if (name == "flexion/extension") deg[static_cast<std::size_t>(k)] = 20 + i;
      if (name == "carrying angle") deg[static_cast<std::size_t>(k)] = 17 + 0.16 * i;
    }
    b.add(i * 0.05, deg, true);
  }
  // the best flexion trial (25°–125°) is the one the trace covers
  for (Measurement& m : e.measurements)
    if (m.direction == "flexion" && m.max_deg == 125) m.started_at = b.trace().started_at;
  e.traces.push_back(b.trace());
  const GradeRequest r = gradeRequestFromExam(e, Standard::Cn2016);
  REQUIRE(r.injured.uncertain_reading.count("flexion"));
  CHECK_FALSE(r.injured.uncertain_reading.count("extension"));
  const GradeResult g = gradeCn2016(r);
  CHECK(g.injured.directions[0].uncertain_reading.find("probably misaligned") != std::string::npos);
  CHECK(g.injured.directions[1].uncertain_reading.empty());
  REQUIRE_FALSE(g.notes.empty());
  CHECK(g.notes.back() == g.injured.directions[0].uncertain_reading);
  // calibrated: no longer uncertain
  e.calibration = calibrationUsed("{}");
  CHECK(gradeRequestFromExam(e, Standard::Cn2016).injured.uncertain_reading.empty());
}
