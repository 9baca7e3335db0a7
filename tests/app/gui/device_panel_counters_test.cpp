// Issue 19 item 10: the Device panel's readouts say only what was measured. The tracker's frame
// counter runs on when the built-in emulator's exam repeats (it is not a device reset), the
// display rate needs enough wall time behind it, and a row with no normal range shows no %.
#include <cmath>

#include <doctest/doctest.h>

#include "app/gui/panels.h"
#include "app/session/scripted_exam.h"

using namespace romscope;
using namespace romscope::app;

TEST_CASE("the scripted emulator's frame counter runs on across the exam's repeats") {
  ExamConfig config;
  const double duration = ExamSimulator(config).duration_s();
  const long per_exam = ExamSimulator(config).frameCount();
  REQUIRE(per_exam > 100);
  ExamSession session;
  ScriptedExam exam(config);
  std::uint32_t previous = 0;
  bool monotonic = true;
  // two and a half repeats, a tenth of a second at a time, as the App feeds it
  for (double t = 0.1; t < 2.5 * duration; t += 0.1) {
    exam.feedUntil(t, &session);
    monotonic = monotonic && session.deviceFrame() >= previous;
    previous = session.deviceFrame();
  }
  CHECK(monotonic);
  CHECK(session.deviceFrame() > static_cast<std::uint32_t>(2 * per_exam));
  CHECK(session.deviceFrame() == session.frames());  // every frame delivered, none missed
}

TEST_CASE("a display rate is claimed only over at least a second of wall time") {
  FrameRateMeter meter;
  std::int64_t now = 5'000'000'000;
  for (int i = 0; i < 5; ++i, now += 244'000) noteDisplayedFrame(&meter, now);  // a screenshot
  CHECK_FALSE(measuredFps(meter).has_value());
  for (int i = 0; i < 200; ++i, now += 16'666'667) noteDisplayedFrame(&meter, now);
  REQUIRE(measuredFps(meter).has_value());
  CHECK(*measuredFps(meter) == doctest::Approx(60.0).epsilon(0.02));
  // slower now: the next full second says so
  for (int i = 0; i < 80; ++i, now += 33'333'333) noteDisplayedFrame(&meter, now);
  CHECK(*measuredFps(meter) == doctest::Approx(30.0).epsilon(0.05));
}

TEST_CASE("no % of normal for a row that has no normal range") {
  const JointPreset shoulder = jointPreset(Joint::Shoulder, Side::Right, AngleMode::Isb);
  REQUIRE(shoulder.angles[0].column == "plane_of_elevation_deg");
  CHECK_FALSE(hasNormalRange(shoulder, 0));  // where the arm is raised, not how far
  CHECK(hasNormalRange(shoulder, 1));        // elevation
  CHECK(hasNormalRange(shoulder, 2));        // axial rotation
  const JointPreset elbow = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  CHECK(hasNormalRange(elbow, 0));        // flexion/extension
  CHECK_FALSE(hasNormalRange(elbow, 1));  // the carrying angle: no clinical norm
  CHECK(hasNormalRange(elbow, 2));        // pronation/supination
}
