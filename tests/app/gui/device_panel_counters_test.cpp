// Issue 19 item 10: the Device panel's readouts say only what was measured. The tracker's frame
// counter runs on when the built-in emulator's exam repeats (it is not a device reset) and the
// display rate needs enough wall time behind it. (A row with no normal range shows no %:
// tests/core/exam/direction_test.cpp, hasNormalRange.)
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
