// Tests app/gui/live_grading.cpp: the Subject panel's CN-2016 line follows the session's trials.
#include "app/gui/live_grading.h"

#include <doctest/doctest.h>

using namespace romscope;
using namespace romscope::app;

namespace {

Measurement passive(Side side, const char* direction, double min_deg, double max_deg,
                    double rom_deg) {
  Measurement m;
  m.side = side;
  m.direction = direction;
  m.mode = ExamMode::Passive;
  m.min_deg = min_deg, m.max_deg = max_deg, m.rom_deg = rom_deg;
  m.sd_deg = 0.3;
  return m;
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
