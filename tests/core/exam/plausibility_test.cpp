// Tests core/exam/plausibility.cpp: an uncalibrated exam whose undriven angle swings while the
// driven one sweeps (carriers off the anatomy) is found, from each trial's trace; a calibrated
// side, a small swing or a small sweep is not.
#include "core/exam/plausibility.h"

#include <string>

#include <doctest/doctest.h>

#include "core/exam/trial_trace.h"

using namespace romscope;

namespace {

int angleIndex(const JointPreset& p, const std::string& name) {
  for (int k = 0; k < 3; ++k)
    if (p.angles[static_cast<std::size_t>(k)].name == name) return k;
  FAIL("no angle " << name);
  return -1;
}

// A right-elbow trial: flexion from 0° to flexion_deg while the carrying angle runs from 17° to
// 17° + carrying_swing_deg, pronation still.
TrialTrace elbowTrace(double flexion_deg, double carrying_swing_deg, const std::string& start) {
  const JointPreset p = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  const int flexion = angleIndex(p, "flexion/extension");
  const int carrying = angleIndex(p, "carrying angle");
  TraceBuilder b;
  b.reset(Side::Right, ExamMode::Passive, start);
  for (int i = 0; i <= 100; ++i) {
    std::array<double, 3> deg{0, 0, 0};
    deg[static_cast<std::size_t>(flexion)] = flexion_deg * i / 100;
    deg[static_cast<std::size_t>(carrying)] = 17 + carrying_swing_deg * i / 100;
    b.add(i * 0.05, deg, true);
  }
  return b.trace();
}

ExamRecord elbowExam(double flexion_deg, double carrying_swing_deg) {
  ExamRecord e;
  e.joint = Joint::Elbow;
  e.side = Side::Right;
  Measurement m;
  m.side = Side::Right;
  m.mode = ExamMode::Passive;
  m.direction = "flexion";
  m.started_at = "2026-12-23T10:00:00Z";
  m.sd_deg = 0.2;
  e.measurements.push_back(m);
  e.traces.push_back(elbowTrace(flexion_deg, carrying_swing_deg, m.started_at));
  return e;
}

}  // namespace

TEST_CASE("the carrying angle swinging 16° while the elbow flexes 130°: carriers misaligned") {
  const ExamRecord e = elbowExam(130, 16);
  const auto found = examAlignment(e);
  REQUIRE(found.size() == 1);
  CHECK(found[0].angle == "carrying angle");
  CHECK(found[0].driven == "flexion/extension");
  CHECK(found[0].range_deg == doctest::Approx(16));
  CHECK(found[0].limit_deg == doctest::Approx(kUndrivenFloorDeg));
  CHECK(found[0].driven_deg == doctest::Approx(130));
  CHECK(findingOf(found, e.measurements[0]) == &found[0]);
  CHECK(misalignmentText(found[0]).find("probably misaligned") != std::string::npos);
  CHECK(misalignmentText(found[0]).find("calibration removes it") != std::string::npos);
}

TEST_CASE("no finding: a small swing, a small sweep, a calibrated side") {
  CHECK(examAlignment(elbowExam(130, 8)).empty());  // within 10°
  CHECK(examAlignment(elbowExam(25, 16)).empty());  // the elbow barely moved
  ExamRecord e = elbowExam(130, 16);
  e.calibration = calibrationUsed("{}");  // anatomical angles: the rule is for carrier frames
  CHECK(examAlignment(e).empty());
  e = elbowExam(130, 16);
  e.traces.clear();  // an exam stored without traces has nothing to check
  CHECK(examAlignment(e).empty());
}

TEST_CASE(
    "the limit grows with the predicted SD; angles with a norm or read in a plane are driven") {
  const JointPreset elbow = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  const int carrying = angleIndex(elbow, "carrying angle");
  const int flexion = angleIndex(elbow, "flexion/extension");
  std::array<AngleSweep, 3> s{};
  for (auto& a : s) a = {true, 0, 0, 0};
  s[static_cast<std::size_t>(flexion)] = {true, 0, 120, 0.2};
  s[static_cast<std::size_t>(carrying)] = {true, 10, 24, 3.0};  // 14° < 5 × 3°
  CHECK_FALSE(checkAlignment(elbow, s));
  s[static_cast<std::size_t>(carrying)].sd_deg = 2.0;  // 14° > 10°
  CHECK(checkAlignment(elbow, s));
  // the ISB shoulder's plane of elevation swings by design; the hip's angles all have norms
  const JointPreset shoulder = jointPreset(Joint::Shoulder, Side::Right, AngleMode::Isb);
  std::array<AngleSweep, 3> sh{};
  for (auto& a : sh) a = {true, -90, 90, 0.2};
  CHECK_FALSE(checkAlignment(shoulder, sh));
  CHECK_FALSE(checkAlignment(jointPreset(Joint::Hip, Side::Right, AngleMode::Isb), sh));
}
