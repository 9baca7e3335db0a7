// Tests core/exam/protocol.cpp: the checklist of a bilateral exam, what is missing, and the best
// of N trials.
#include "core/exam/protocol.h"

#include <doctest/doctest.h>

#include "core/exam/exam_run.h"

using namespace romscope;

namespace {

Measurement trialOf(Side side, const char* direction, ExamMode mode, double rom) {
  Measurement m;
  m.side = side;
  m.direction = direction;
  m.mode = mode;
  m.rom_deg = rom;
  return m;
}

ProtocolSpec bilateralElbow() {
  ProtocolSpec spec;
  spec.joint = Joint::Elbow;
  spec.side = Side::Left;  // injured
  spec.protocol = Protocol::Bilateral;
  spec.trials = 3;
  return spec;
}

}  // namespace

TEST_CASE("a bilateral elbow exam: the injured side first, every direction, active and passive") {
  const auto list = protocolChecklist(bilateralElbow(), {});
  REQUIRE(list.size() == 2 * 4 * 2);
  CHECK(list[0].side == Side::Left);
  CHECK(list[0].direction.slug == "flexion");
  CHECK(list[0].mode == ExamMode::Active);
  CHECK(list[1].direction.slug == "flexion");
  CHECK(list[1].mode == ExamMode::Passive);
  CHECK(list[2].direction.slug == "extension");
  CHECK(list[7].direction.slug == "supination");
  CHECK(list[8].side == Side::Right);
  CHECK(list[15].side == Side::Right);
  for (const auto& item : list) {
    CHECK(item.done == 0);
    CHECK(item.required == 3);
    CHECK_FALSE(item.complete());
  }
  CHECK(protocolMissing(bilateralElbow(), {}).size() == 16);
}

TEST_CASE("the exam knows what is still missing") {
  ProtocolSpec spec = bilateralElbow();
  std::vector<Measurement> exam;
  for (int i = 0; i < 3; ++i) {
    appendTrial(&exam, {trialOf(Side::Left, "flexion", ExamMode::Active, 100 + i),
                        trialOf(Side::Left, "extension", ExamMode::Active, 0)});
  }
  appendTrial(&exam, {trialOf(Side::Right, "flexion", ExamMode::Passive, 140)});
  appendTrial(&exam, {trialOf(Side::Right, "flexion", ExamMode::Active, 150)});  // other side
  const auto list = protocolChecklist(spec, exam);
  CHECK(list[0].done == 3);
  CHECK(list[0].complete());
  CHECK(list[2].done == 3);  // left extension, active
  CHECK(list[1].done == 0);  // left flexion, passive
  auto missing = protocolMissing(spec, exam);
  REQUIRE(missing.size() == 14);
  CHECK(missing[0].side == Side::Left);
  CHECK(missing[0].direction.slug == "flexion");
  CHECK(missing[0].mode == ExamMode::Passive);
  for (const auto& m : missing)
    if (m.side == Side::Right && m.direction.slug == "flexion") CHECK(m.done == 1);
  // a unilateral active-only exam of the left elbow needs four directions, two done
  spec.protocol = Protocol::Unilateral;
  spec.passive = false;
  CHECK(protocolChecklist(spec, exam).size() == 4);
  missing = protocolMissing(spec, exam);
  REQUIRE(missing.size() == 2);
  CHECK(missing[0].direction.slug == "pronation");
  CHECK(missing[1].direction.slug == "supination");
  spec.trials = 1;
  spec.protocol = Protocol::Bilateral;
  CHECK(protocolMissing(spec, exam).size() == 2 + 3);
}

TEST_CASE("a midline joint has one side, whatever the protocol") {
  ProtocolSpec spec;
  spec.joint = Joint::Neck;
  spec.protocol = Protocol::Bilateral;
  const auto list = protocolChecklist(spec, {});
  CHECK(list.size() == 6 * 2);
  for (const auto& item : list) CHECK(item.side == spec.side);
}

TEST_CASE("bestTrial: the largest ROM of its side, direction and mode; ties go to the earlier") {
  std::vector<Measurement> exam;
  for (double rom : {120.0, 131.0, 128.0, 131.0})
    appendTrial(&exam, {trialOf(Side::Right, "flexion", ExamMode::Active, rom)});
  appendTrial(&exam, {trialOf(Side::Right, "flexion", ExamMode::Passive, 145)});
  appendTrial(&exam, {trialOf(Side::Left, "flexion", ExamMode::Active, 150)});
  const auto best = bestTrial(exam, Side::Right, "flexion", ExamMode::Active);
  REQUIRE(best);
  CHECK(best->rom_deg == 131.0);
  CHECK(best->trial == 2);
  CHECK(bestTrial(exam, Side::Right, "flexion", ExamMode::Passive)->rom_deg == 145.0);
  CHECK(bestTrial(exam, Side::Left, "flexion", ExamMode::Active)->trial == 1);
  CHECK_FALSE(bestTrial(exam, Side::Left, "extension", ExamMode::Active));
  // order in the vector does not decide a tie: the trial number does
  std::swap(exam[1], exam[3]);
  CHECK(bestTrial(exam, Side::Right, "flexion", ExamMode::Active)->trial == 2);
}
