// Tests core/exam/exam_run.cpp against the emulator's subject (core/sim): the neutral waits for
// the subject to hold still, and a trial reads the scripted ROM of each direction.
#include <doctest/doctest.h>

#include "core/exam/exam_run.h"
#include "exam_frames.h"

using namespace romscope;
using namespace romscope::test;

namespace {

// The subject holds `hold_s` still, then moves each graded angle to 90 % of its normal in the
// positive direction and back, then the negative direction and back.
ExamConfig subject(Joint joint, Side side, double hold_s = 2.0) {
  ExamConfig c;
  c.joint = joint;
  c.side = side;
  c.seed = 11;
  c.neutral_hold_s = hold_s;
  return c;
}

// Feeds the simulator's frames with time ≤ until_s; false once the exam is over.
bool feedUntil(ExamSimulator* sim, ExamRun* run, double until_s) {
  SimFrame f;
  while (sim->next(&f)) {
    const JointFrame o = simFrame(f);
    run->process(o.distal, &o.proximal, f.frame, f.time_s);
    if (f.time_s >= until_s) return true;
  }
  return false;
}

const Measurement& find(const std::vector<Measurement>& ms, const char* slug) {
  for (const auto& m : ms)
    if (m.direction == slug) return m;
  FAIL("no measurement of " << slug);
  return ms.front();
}

}  // namespace

TEST_CASE("no neutral while the subject moves: the exam never holds still for 2 s") {
  const ExamConfig cfg = subject(Joint::Elbow, Side::Right);
  ExamSimulator sim(cfg);
  ExamRun run(simConfig(cfg));
  REQUIRE(feedUntil(&sim, &run, 2.5));  // the elbow has begun to flex
  run.captureNeutral();
  double most = 0;
  while (feedUntil(&sim, &run, 0)) most = std::max(most, run.neutralProgress());
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  // the longest still stretch after the flexion is about 1.2 s (the holds between motions)
  CHECK(most > 0.4);
  CHECK(most < 0.7);
  CHECK_FALSE(run.last().valid);
}

TEST_CASE("elbow exam on the emulator: neutral when still, flexion and forearm rotation") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(side);
    const ExamConfig cfg = subject(Joint::Elbow, side, 3.0);
    ExamSimulator sim(cfg);
    ExamRun run(simConfig(cfg));
    run.captureNeutral();
    REQUIRE(feedUntil(&sim, &run, 1.0));
    CHECK(run.phase() == ExamPhase::CapturingNeutral);
    CHECK(run.neutralProgress() == doctest::Approx(0.5).epsilon(0.02));
    REQUIRE(feedUntil(&sim, &run, 2.04));  // to the frame at 2.05 s
    REQUIRE(run.phase() == ExamPhase::Ready);
    CHECK(run.pipeline().neutralDistal().stillness_deg < 1.0);
    TrialSpec spec;
    spec.side = side;
    REQUIRE(run.startTrial(spec));
    CHECK_FALSE(feedUntil(&sim, &run, 1e9));  // to the end of the exam
    const auto ms = run.stopTrial();
    REQUIRE(ms.size() == 4);
    // 90 % of the normal ranges: flexion 135° (extension has a norm of 0: none scripted),
    // pronation and supination 72°
    const Measurement& flexion = find(ms, "flexion");
    CHECK(flexion.rom_deg == doctest::Approx(135).epsilon(0.01));
    CHECK(flexion.sd_deg > 0.01);
    CHECK(flexion.sd_deg < 1.0);
    const Measurement& extension = find(ms, "extension");
    CHECK(extension.rom_deg < 1.5);
    CHECK(extension.rom_deg == doctest::Approx(-flexion.min_deg));
    CHECK_FALSE(extension.confined);
    CHECK(find(ms, "pronation").rom_deg == doctest::Approx(72).epsilon(0.02));
    CHECK(find(ms, "supination").rom_deg == doctest::Approx(72).epsilon(0.02));
    // the occluded distal marker leaves three: every frame valid
    CHECK(flexion.valid_fraction == 1.0);
    CHECK(flexion.frames == sim.frameCount() - 124);  // all but those at t ≤ 2.05 s
    CHECK(flexion.duration_s ==
          doctest::Approx(static_cast<double>(sim.frameCount() - 1) / 60 - 2.05));
    CHECK(flexion.side == side);
  }
}

TEST_CASE("wrist exam on the emulator: flexion and extension from one trial") {
  const ExamConfig cfg = subject(Joint::Wrist, Side::Left, 2.5);
  ExamSimulator sim(cfg);
  ExamRun run(simConfig(cfg));
  run.captureNeutral();
  REQUIRE(feedUntil(&sim, &run, 2.2));
  REQUIRE(run.phase() == ExamPhase::Ready);
  REQUIRE(run.startTrial({}));
  feedUntil(&sim, &run, 1e9);
  const auto ms = run.stopTrial();
  REQUIRE(ms.size() == 4);
  CHECK(find(ms, "flexion").rom_deg == doctest::Approx(72).epsilon(0.02));           // 0.9 × 80°
  CHECK(find(ms, "extension").rom_deg == doctest::Approx(63).epsilon(0.02));         // 0.9 × 70°
  CHECK(find(ms, "ulnar_deviation").rom_deg == doctest::Approx(27).epsilon(0.03));   // × 30°
  CHECK(find(ms, "radial_deviation").rom_deg == doctest::Approx(18).epsilon(0.04));  // × 20°
}
