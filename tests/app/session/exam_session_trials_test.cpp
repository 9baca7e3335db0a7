// The visualiser's exam runs the core exam (core/exam): a stopped exam leaves one measurement
// per direction, numbered trial by trial, kept across a change of side.
#include <doctest/doctest.h>

#include "app/session/exam_session.h"
#include "app/session/scripted_exam.h"
#include "core/exam/protocol.h"
#include "support/scripted_subject.h"

using namespace romscope;
using namespace romscope::app;

namespace {

// still for 2 s, then elbow flexion to 90 % of normal and back, … (tests/support)
ExamConfig exam() {
  return test::scriptedElbowExam();
}

}  // namespace

TEST_CASE("each stopped exam adds a trial of every elbow direction") {
  ExamSession session;
  ScriptedExam script(exam());
  session.captureNeutral();
  script.feedUntil(2.1, &session);
  REQUIRE(session.neutralState() == NeutralState::Ready);
  CHECK(session.neutralStillnessDeg() > 0);
  CHECK(session.neutralStillnessDeg() < 1.0);
  CHECK(session.measurements().empty());
  session.startExam();
  CHECK(session.examRunning());
  script.feedUntil(14.0, &session);
  session.stopExam();
  CHECK_FALSE(session.examRunning());
  const auto& ms = session.measurements();
  REQUIRE(ms.size() == 4);
  CHECK(ms[0].direction == "flexion");
  CHECK(ms[0].trial == 1);
  CHECK(ms[0].mode == ExamMode::Active);
  CHECK(ms[0].side == Side::Right);
  // the script flexes to 90 % of the normal 150° and turns the forearm to 90 % of 80°
  CHECK(ms[0].rom_deg == doctest::Approx(135).epsilon(0.02));
  CHECK(ms[0].rom_deg == doctest::Approx(session.rom().extents()[0].max_deg));
  CHECK(ms[1].direction == "extension");
  CHECK(ms[1].rom_deg < 2.0);
  CHECK(ms[2].direction == "pronation");
  CHECK(ms[2].rom_deg == doctest::Approx(72).epsilon(0.03));
  CHECK(ms[3].rom_deg == doctest::Approx(72).epsilon(0.03));

  // a passive trial, then the other side: the measurements stay
  session.setTrialMode(ExamMode::Passive);
  session.startExam();
  script.feedUntil(20.0, &session);
  session.stopExam();
  REQUIRE(session.measurements().size() == 8);
  CHECK(session.measurements()[4].mode == ExamMode::Passive);
  CHECK(session.measurements()[4].trial == 1);
  ExamSettings left = session.settings();
  left.side = Side::Left;
  session.apply(left);
  CHECK(session.measurements().size() == 8);
  CHECK(session.neutralState() == NeutralState::None);
  ProtocolSpec spec;
  spec.protocol = Protocol::Bilateral;
  spec.trials = 1;
  CHECK(protocolMissing(spec, session.measurements()).size() == 8);  // the left side
  session.clearMeasurements();
  CHECK(session.measurements().empty());
}
