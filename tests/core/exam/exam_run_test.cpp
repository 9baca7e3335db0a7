// Tests core/exam/exam_run.cpp on exact scripted frames: the neutral under the stillness rule,
// trials per direction with their SD, valid fraction and duration, and trial numbering.
#include "core/exam/exam_run.h"

#include <cmath>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "exam_frames.h"

using namespace romscope;
using namespace romscope::test;

namespace {

constexpr double kRate = 64.0;  // exact frame times

struct Clock {
  long frame = 0;
  double time() const { return static_cast<double>(frame) / kRate; }
};

const AngleFrame& feed(ExamRun* run, Clock* clock, const Eigen::Matrix3d& R,
                       const Eigen::Matrix3d& body = Eigen::Matrix3d::Identity()) {
  const JointFrame f = jointAt(R, body);
  const AngleFrame& a = run->process(f.distal, &f.proximal, clock->frame, clock->time());
  ++clock->frame;
  return a;
}

// A run whose neutral is the joint at identity, captured from 2 s still.
ExamRun readyRun(Joint joint, Clock* clock) {
  ExamRun run(twoCarrierConfig(joint));
  run.captureNeutral();
  for (int i = 0; i <= 128; ++i) feed(&run, clock, Eigen::Matrix3d::Identity());
  REQUIRE(run.phase() == ExamPhase::Ready);
  return run;
}

const Measurement& find(const std::vector<Measurement>& ms, const char* slug) {
  for (const auto& m : ms)
    if (m.direction == slug) return m;
  FAIL("no measurement of " << slug);
  return ms.front();
}

}  // namespace

TEST_CASE("the neutral: no reading before it, restarts on motion, completes after a still window") {
  ExamRun run(twoCarrierConfig(Joint::Elbow));
  Clock clock;
  CHECK(run.phase() == ExamPhase::NeedsNeutral);
  CHECK(feed(&run, &clock, Eigen::Matrix3d::Identity()).reason == InvalidReason::NoNeutral);
  CHECK_FALSE(run.startTrial({}));
  run.captureNeutral();
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  // 1 s still, then the elbow flexes 5°: the window restarts at that frame
  for (int i = 0; i < 64; ++i) feed(&run, &clock, about(2, 0.2 * std::sin(i * 0.3)));
  CHECK(run.neutralProgress() == doctest::Approx(63.0 / 128));
  const long restart = clock.frame;
  feed(&run, &clock, about(2, 5));
  CHECK(run.neutralProgress() == 0);
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  // the whole subject sways but the joint holds: the joint's stillness is what counts
  for (int i = 0; i < 127; ++i) {
    const AngleFrame& a = feed(&run, &clock, about(2, 5), about(1, 0.08 * i));
    CHECK_FALSE(a.valid);
  }
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  CHECK(run.neutralProgress() == doctest::Approx(127.0 / 128));
  CHECK(run.neutralMotionDeg() < 1e-6);
  const AngleFrame& done = feed(&run, &clock, about(2, 5), about(1, 10));
  REQUIRE(run.phase() == ExamPhase::Ready);
  CHECK(run.neutralProgress() == 1.0);
  // the neutral is the mean of the window since the restart, the flexed joint
  CHECK(run.pipeline().neutralFrames() == clock.frame - restart);
  CHECK(done.valid);
  CHECK(std::abs(done.clinical_deg[0]) < 1e-6);
  CHECK(feed(&run, &clock, about(2, 45)).clinical_deg[0] == doctest::Approx(40));
}

TEST_CASE("a frame without the proximal carrier cannot feed the neutral") {
  ExamRun run(twoCarrierConfig(Joint::Knee));
  run.captureNeutral();
  const JointFrame f = jointAt(Eigen::Matrix3d::Identity());
  for (int i = 0; i < 300; ++i) run.process(f.distal, nullptr, i, i / kRate);
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  CHECK(run.neutralProgress() == 0);
  CHECK(run.last().reason == InvalidReason::Occluded);
}

TEST_CASE("no neutral to capture from an anatomical zero; a given neutral is ready at once") {
  PipelineConfig anatomical = twoCarrierConfig(Joint::Elbow);
  anatomical.anatomy = AnatomicalAlignment{};
  ExamRun zero(anatomical);
  CHECK(zero.phase() == ExamPhase::Ready);
  zero.captureNeutral();
  CHECK(zero.phase() == ExamPhase::Ready);

  ExamRun given(twoCarrierConfig(Joint::Elbow));
  const JointFrame f = jointAt(about(2, 10));
  given.setNeutral(f.distal, &f.proximal);
  CHECK(given.phase() == ExamPhase::Ready);
  const JointFrame g = jointAt(about(2, 30));
  CHECK(given.process(g.distal, &g.proximal, 0, 0).clinical_deg[0] == doctest::Approx(20));
}

TEST_CASE("one trial gives every direction: ROM from neutral, SD at the extremes, validity") {
  Clock clock;
  ExamRun run = readyRun(Joint::Wrist, &clock);
  CHECK(run.directions().size() == 4);
  TrialSpec spec;
  spec.side = Side::Right;
  spec.mode = ExamMode::Passive;
  spec.muscle = {{"flexion", 4}};
  spec.started_at = "2026-12-15T10:00:00Z";
  REQUIRE(run.startTrial(spec));
  CHECK(run.phase() == ExamPhase::Trial);
  CHECK_FALSE(run.startTrial(spec));
  // flexion to 70°, extension to 55°, radial deviation 15°, with 10 frames occluded
  for (int i = 0; i < 70; ++i) feed(&run, &clock, about(2, i));
  {  // the peak seen with three distal markers: a larger SD there
    JointFrame f = jointAt(about(2, 70));
    f.distal.visible[1] = false;
    REQUIRE(run.process(f.distal, &f.proximal, clock.frame, clock.time()).valid);
    ++clock.frame;
  }
  for (int i = 70; i >= -55; --i) feed(&run, &clock, about(2, i));
  for (int i = 0; i < 10; ++i) {
    JointFrame f = jointAt(Eigen::Matrix3d::Identity());
    f.distal.visible[0] = f.distal.visible[1] = false;
    run.process(f.distal, &f.proximal, clock.frame, clock.time());
    ++clock.frame;
  }
  for (int i = 0; i <= 15; ++i) feed(&run, &clock, about(0, -i));
  CHECK(run.trialFrames() == 71 + 126 + 10 + 16);
  const auto& ext = run.trialExtents();
  CHECK(ext[0].extent.max_deg == doctest::Approx(70));
  CHECK(ext[0].extent.min_deg == doctest::Approx(-55));
  CHECK(ext[0].sd_at_max_deg > 0);
  CHECK(ext[0].sd_at_min_deg > 0);
  CHECK(ext[0].sd_at_max_deg > 1.2 * ext[0].sd_at_min_deg);
  CHECK(ext[0].extent.max_frame == 129 + 70);

  const std::vector<Measurement> ms = run.stopTrial();
  CHECK(run.phase() == ExamPhase::Ready);
  REQUIRE(ms.size() == 4);
  const Measurement& flexion = find(ms, "flexion");
  CHECK(flexion.rom_deg == doctest::Approx(70));
  CHECK(flexion.min_deg == doctest::Approx(-55));
  CHECK(flexion.max_deg == doctest::Approx(70));
  CHECK_FALSE(flexion.confined);
  CHECK(flexion.sd_deg == doctest::Approx(ext[0].sd_at_max_deg));
  CHECK(flexion.muscle == 4);
  CHECK(flexion.mode == ExamMode::Passive);
  CHECK(flexion.side == Side::Right);
  CHECK(flexion.started_at == "2026-12-15T10:00:00Z");
  CHECK(flexion.frames == 223);
  CHECK(flexion.valid_fraction == doctest::Approx(213.0 / 223.0));
  CHECK(flexion.duration_s == doctest::Approx(223 / kRate));
  const Measurement& extension = find(ms, "extension");
  CHECK(extension.rom_deg == doctest::Approx(55));
  CHECK(extension.sd_deg == doctest::Approx(ext[0].sd_at_min_deg));
  CHECK_FALSE(extension.muscle);
  CHECK(find(ms, "radial_deviation").rom_deg == doctest::Approx(15));
  CHECK(find(ms, "ulnar_deviation").rom_deg == doctest::Approx(0).epsilon(1e-6));

  // the trace reaches the extremes the measurements were read from, and shows the occlusion
  const TrialTrace& trace = run.trialTrace();
  CHECK(trace.side == Side::Right);
  CHECK(trace.mode == ExamMode::Passive);
  CHECK(trace.started_at == "2026-12-15T10:00:00Z");
  CHECK(traceCovers(trace, flexion));
  CHECK(trace.bucket_ms == 50);
  CHECK(trace.buckets.size() == static_cast<std::size_t>(std::ceil(222 / kRate / 0.05)));
  std::int32_t hi = INT32_MIN, lo = INT32_MAX;
  int empty = 0;
  for (const TraceBucket& b : trace.buckets) {
    if (b.lo_cdeg[0] == TraceBucket::kNone) {
      ++empty;
      continue;
    }
    hi = std::max(hi, b.hi_cdeg[0]);
    lo = std::min(lo, b.lo_cdeg[0]);
  }
  CHECK(hi == static_cast<std::int32_t>(std::lround(flexion.max_deg * 100)));
  CHECK(lo == static_cast<std::int32_t>(std::lround(flexion.min_deg * 100)));
  CHECK(empty >= 2);  // 10 occluded frames span 156 ms
  CHECK(traceProblem(trace).empty());
  CHECK(run.stopTrial().empty());  // no trial running
}

TEST_CASE("a trial confined to one side of neutral (CN-2016 C.7 note 2)") {
  Clock clock;
  ExamRun run = readyRun(Joint::Wrist, &clock);
  TrialSpec spec;
  spec.directions = {*findDirection(run.preset(), "flexion"),
                     *findDirection(run.preset(), "extension")};
  REQUIRE(run.startTrial(spec));
  for (int i = 10; i <= 50; ++i) feed(&run, &clock, about(2, i));
  const auto ms = run.stopTrial();
  REQUIRE(ms.size() == 2);
  // the readings are the end positions (directionReading): flexion 50°, extension −10°,
  // confined (the grading counts note (2)'s 40° arc); each with the SD at its extreme
  CHECK(ms[0].direction == "flexion");
  CHECK(ms[0].rom_deg == doctest::Approx(50));
  CHECK_FALSE(ms[0].confined);
  const auto& e = run.trialExtents()[0];
  CHECK(ms[0].sd_deg == doctest::Approx(e.sd_at_max_deg));
  CHECK(ms[1].direction == "extension");
  CHECK(ms[1].rom_deg == doctest::Approx(-10));
  CHECK(ms[1].sd_deg == doctest::Approx(e.sd_at_min_deg));
  CHECK(ms[1].confined);
  CHECK(!ms[0].started_at.empty());  // now, in UTC
  CHECK(ms[0].started_at.back() == 'Z');
}

TEST_CASE("a trial without a valid frame still reports every direction") {
  Clock clock;
  ExamRun run = readyRun(Joint::Knee, &clock);
  REQUIRE(run.startTrial({}));
  JointFrame f = jointAt(Eigen::Matrix3d::Identity());
  f.proximal.visible = {};
  for (int i = 0; i < 5; ++i) run.process(f.distal, &f.proximal, i, 3 + i / kRate);
  const auto ms = run.stopTrial();
  REQUIRE(ms.size() == 2);
  for (const auto& m : ms) {
    CHECK(m.rom_deg == 0);
    CHECK_FALSE(m.confined);
    CHECK(m.frames == 5);
    CHECK(m.valid_fraction == 0);
  }
}

TEST_CASE("a direction that reads no angle of the joint is an input error naming it") {
  Clock clock;
  ExamRun run = readyRun(Joint::Knee, &clock);
  TrialSpec spec;
  spec.directions = run.directions();
  spec.directions[0].slug = "bogus";
  spec.directions[0].angle = 3;
  try {
    run.startTrial(spec);
    FAIL("startTrial accepted angle 3");
  } catch (const InputError& e) {
    CHECK(e.kind() == ErrorKind::Input);
    CHECK(std::string(e.what()).find("\"bogus\"") != std::string::npos);
    CHECK(std::string(e.what()).find("angle 3") != std::string::npos);
  }
  CHECK(run.phase() == ExamPhase::Ready);  // nothing started
  spec.directions[0].angle = 0;
  spec.directions[0].plane_angle = -2;
  CHECK_THROWS_AS(run.startTrial(spec), InputError);
}

TEST_CASE("capturing a new neutral drops the running trial") {
  Clock clock;
  ExamRun run = readyRun(Joint::Elbow, &clock);
  REQUIRE(run.startTrial({}));
  feed(&run, &clock, about(2, 30));
  run.captureNeutral();
  CHECK(run.phase() == ExamPhase::CapturingNeutral);
  CHECK(run.stopTrial().empty());
  // the old neutral does not read the frames while the new one is taken
  CHECK_FALSE(feed(&run, &clock, about(2, 30)).valid);
}

TEST_CASE("appendTrial numbers trials per side, direction and mode; all are kept") {
  std::vector<Measurement> exam;
  const auto trial = [](Side side, ExamMode mode, double flexion) {
    Measurement f, e;
    f.side = e.side = side;
    f.mode = e.mode = mode;
    f.direction = "flexion";
    e.direction = "extension";
    f.rom_deg = flexion;
    return std::vector<Measurement>{f, e};
  };
  appendTrial(&exam, trial(Side::Right, ExamMode::Active, 120));
  appendTrial(&exam, trial(Side::Right, ExamMode::Active, 130));
  appendTrial(&exam, trial(Side::Right, ExamMode::Passive, 140));
  appendTrial(&exam, trial(Side::Left, ExamMode::Active, 145));
  appendTrial(&exam, trial(Side::Right, ExamMode::Active, 125));
  REQUIRE(exam.size() == 10);
  const int expected[] = {1, 1, 2, 2, 1, 1, 1, 1, 3, 3};
  for (std::size_t i = 0; i < exam.size(); ++i) CHECK(exam[i].trial == expected[i]);
  // a gap (a trial deleted) is not refilled: numbers follow the largest
  exam.erase(exam.begin() + 2, exam.begin() + 4);
  appendTrial(&exam, trial(Side::Right, ExamMode::Active, 110));
  CHECK(exam.back().trial == 4);
}

TEST_CASE("the ISB shoulder: flexion, extension, abduction and adduction read in their planes") {
  struct Motion {
    int axis;
    double deg;
    const char* slug;
  };
  // +Z swings the arm forward, −X out to the side (ISB axes, right side)
  const Motion motions[] = {
      {2, 150, "flexion"}, {2, -50, "extension"}, {0, -160, "abduction"}, {0, 30, "adduction"}};
  for (Side side : {Side::Right, Side::Left}) {
    for (const Motion& motion : motions) {
      CAPTURE(motion.slug);
      Clock clock;
      ExamRun run(twoCarrierConfig(Joint::Shoulder, side));
      run.captureNeutral();
      for (int i = 0; i <= 128; ++i) feed(&run, &clock, Eigen::Matrix3d::Identity());
      REQUIRE(run.phase() == ExamPhase::Ready);
      REQUIRE(run.startTrial({}));
      const double mirror = side == Side::Left && motion.axis == 0 ? -1 : 1;
      for (int i = 0; i <= 100; ++i)
        feed(&run, &clock, about(motion.axis, mirror * motion.deg * i / 100.0));
      const std::vector<Measurement> ms = run.stopTrial();
      REQUIRE(ms.size() == 6);
      for (const Measurement& m : ms) {
        CAPTURE(m.direction);
        if (m.direction == motion.slug) {
          CHECK(m.rom_deg == doctest::Approx(std::abs(motion.deg)).epsilon(1e-6));
          CHECK(m.sd_deg > 0);
        } else {
          CHECK(m.rom_deg < 1e-6);
        }
      }
    }
  }
}
