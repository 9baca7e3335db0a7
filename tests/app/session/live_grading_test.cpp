// Tests app/gui/live_grading.cpp: the Subject panel's CN-2016 line follows the session's trials.
#include "app/session/live_grading.h"

#include <array>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/exam/trial_trace.h"
#include "support/measurements.h"

using namespace romscope;
using namespace romscope::app;

namespace {

// one passive trial (tests/support/measurements.h)
Measurement passive(Side side, const char* direction, double min_deg, double max_deg,
                    double rom_deg) {
  return test::passiveTrial(side, direction, min_deg, max_deg, rom_deg);
}

}  // namespace

TEST_CASE("live grading: not graded until every direction has a passive trial, then the loss") {
  LiveGrader grader;
  std::vector<Measurement> ms;
  const LiveGrading* g = &grader.update(Joint::Elbow, Side::Right, Protocol::Bilateral, ms);
  CHECK_FALSE(g->result);
  CHECK(g->not_graded.find("passive") != std::string::npos);
  Measurement active = passive(Side::Right, "flexion", 0, 100, 100);
  active.mode = ExamMode::Active;
  ms.push_back(active);  // an active trial does not count
  ms.push_back(passive(Side::Right, "flexion", 0, 100, 100));
  g = &grader.update(Joint::Elbow, Side::Right, Protocol::Bilateral, ms);
  CHECK_FALSE(g->result);
  CHECK(g->not_graded.find("extension") != std::string::npos);
  // the same, for the panel to say in Chinese: what is missing, by side and direction
  REQUIRE(g->missing.size() == 1);
  CHECK(g->missing[0].side == Side::Right);
  CHECK(g->missing[0].direction == "extension");
  CHECK_FALSE(g->joint_not_graded);
  ms.push_back(passive(Side::Right, "extension", 0, 100, 0));
  g = &grader.update(Joint::Elbow, Side::Right, Protocol::Bilateral, ms);
  REQUIRE(g->result);
  const double alone = g->result->injured.joint_loss_pct;
  CHECK(alone > 0);
  CHECK_FALSE(g->result->contralateral);
  CHECK(g->result->net_loss_pct == alone);
  // the other side's first passive trial: the grading waits for its other direction
  ms.push_back(passive(Side::Left, "flexion", 0, 145, 145));
  g = &grader.update(Joint::Elbow, Side::Right, Protocol::Bilateral, ms);
  CHECK_FALSE(g->result);
  REQUIRE(g->missing.size() == 1);
  CHECK(g->missing[0].side == Side::Left);
  CHECK(g->missing[0].direction == "extension");
  ms.pop_back();
  // the other side's passive trials become the contralateral (note 3)
  ms.push_back(passive(Side::Left, "flexion", 0, 145, 145));
  ms.push_back(passive(Side::Left, "extension", 0, 145, 0));
  g = &grader.update(Joint::Elbow, Side::Right, Protocol::Bilateral, ms);
  REQUIRE(g->result);
  REQUIRE(g->result->contralateral);
  CHECK(g->result->net_loss_pct ==
        doctest::Approx(alone - g->result->contralateral->joint_loss_pct));
  // a joint C.7 does not grade says so
  g = &grader.update(Joint::Neck, Side::Right, Protocol::Unilateral, ms);
  CHECK_FALSE(g->result);
  CHECK_FALSE(g->not_graded.empty());
  CHECK(g->joint_not_graded);
  CHECK(g->missing.empty());
}

TEST_CASE("live grading: an uncalibrated trial whose carrying angle swung is graded uncertain") {
  std::vector<Measurement> ms = {passive(Side::Right, "flexion", 0, 130, 130),
                                 passive(Side::Right, "extension", 0, 130, 0)};
  for (Measurement& m : ms) m.started_at = "2026-12-23T10:00:00Z";
  const JointPreset p = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  TraceBuilder trace;
  trace.reset(Side::Right, ExamMode::Passive, "2026-12-23T10:00:00Z");
  for (int i = 0; i <= 130; ++i) {
    std::array<double, 3> deg{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (p.angles[k].name == "flexion/extension") deg[k] = i;
      if (p.angles[k].name == "carrying angle") deg[k] = 17 + 16.0 * i / 130;
    }
    trace.add(i / 60.0, deg, true);
  }
  const std::vector<TrialTrace> traces = {trace.trace()};
  LiveGrader uncalibrated;
  const LiveGrading& g = uncalibrated.update(Joint::Elbow, Side::Right, Protocol::Unilateral, ms,
                                             traces, CalibrationUsed{});
  REQUIRE(g.result);
  CHECK(g.result->injured.directions[0].uncertain_reading.find("probably misaligned") !=
        std::string::npos);
  LiveGrader calibrated;
  const LiveGrading& c = calibrated.update(Joint::Elbow, Side::Right, Protocol::Unilateral, ms,
                                           traces, calibrationUsed("{}"));
  REQUIRE(c.result);
  CHECK(c.result->injured.directions[0].uncertain_reading.empty());
}
