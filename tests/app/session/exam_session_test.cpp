// The visualiser's exam model without any window: neutral capture with its stillness check, the
// ROM of a started exam, marker diagnostics, and replay through SourceControl.
#include "app/session/exam_session.h"

#include <cmath>
#include <filesystem>

#include <doctest/doctest.h>

#include "app/session/scripted_exam.h"
#include "app/session/source_control.h"
#include "core/io/recording.h"
#include "support/scripted_subject.h"

using namespace romscope;
using namespace romscope::app;

namespace {

// still for 2 s, then elbow flexion to 90 % of normal and back, … (tests/support)
ExamConfig exam() {
  return test::scriptedElbowExam();
}

}  // namespace

TEST_CASE("neutral capture finishes after the still window and the exam follows the subject") {
  ExamSession session;
  ScriptedExam script(exam());
  script.feedUntil(0.1, &session);
  CHECK(session.neutralState() == NeutralState::None);
  CHECK_FALSE(session.last().valid);
  session.captureNeutral();
  script.feedUntil(1.0, &session);
  CHECK(session.neutralState() == NeutralState::Capturing);
  CHECK(session.neutralProgress() > 0.3);
  CHECK(session.neutralProgress() < 0.7);
  script.feedUntil(2.3, &session);
  REQUIRE(session.neutralState() == NeutralState::Ready);
  CHECK(session.neutralStillnessDeg() < 1.0);
  session.startExam();
  script.feedUntil(12.0, &session);
  const RomExtent& flexion = session.rom().extents()[0];
  REQUIRE_FALSE(flexion.empty());
  // the script flexes to 90 % of the normal 150° = 135°
  CHECK(flexion.max_deg == doctest::Approx(135).epsilon(0.02));
  CHECK(flexion.min_deg < 2.0);
  CHECK(session.series(0).size() > 600);
  CHECK(session.jointRotation().has_value());
  session.stopExam();
  const double max_before = session.rom().extents()[0].max_deg;
  script.feedUntil(20.0, &session);
  CHECK(session.rom().extents()[0].max_deg == max_before);  // stopped: the table holds
}

TEST_CASE("motion during the neutral window restarts it") {
  ExamSession session;
  ScriptedExam script(exam());
  script.feedUntil(1.5, &session);  // still phase
  session.captureNeutral();
  // from 2 s the elbow moves: a window started at 1.5 s cannot complete while it moves
  script.feedUntil(3.0, &session);
  CHECK(session.neutralState() == NeutralState::Capturing);
  CHECK(session.neutralProgress() < 0.6);
}

TEST_CASE("marker diagnostics label every carrier and report residuals and occlusion") {
  ExamSession session;
  ScriptedExam script(exam());
  script.feedUntil(0.5, &session);
  const auto& carriers = session.carriers();
  REQUIRE(carriers.size() == 2);
  for (const auto& c : carriers) {
    CHECK(c.valid);
    CHECK(c.visible == c.count);
    CHECK(c.rms_mm < 0.6);
    CHECK_FALSE(c.slipped);
    CHECK(c.history.size() == 31);  // frames at t = 0, 1/60, …, 0.5 s
  }
  int labelled = 0;
  for (const auto& m : session.markers())
    if (m.carrier >= 0) {
      ++labelled;
      CHECK(std::isfinite(m.residual_mm));
      CHECK(m.residual_mm < 1.5);
    }
  CHECK(labelled == carriers[0].count + carriers[1].count);
  // the exam hides one distal marker for 0.6 s mid-exam: the diagnostics must say so
  bool occluded = false;
  for (double t = 1; t < 60 && !occluded; t += 0.1) {
    script.feedUntil(t, &session);
    occluded = session.carriers()[1].visible < session.carriers()[1].count;
  }
  CHECK(occluded);
}

TEST_CASE("a recording replays through SourceControl with scrubbing and speed") {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "romscope_gui_replay_test.rsrec";
  {
    RecordingWriter writer(path, RecordingHeader{"test", "", 60, ""});
    ExamSimulator sim(exam());
    SimFrame f;
    for (int i = 0; i < 600 && sim.next(&f); ++i)
      writer.append(trackerFrameFromSim(f, static_cast<std::int64_t>(f.time_s * 1e9)));
  }
  SourceControl source;
  SourceRequest r;
  r.kind = SourceKind::Recording;
  r.address = path.string();
  source.open(r);
  REQUIRE(source.replaying());
  CHECK(source.replayDuration() == doctest::Approx(599.0 / 60).epsilon(0.01));
  ExamSession session;
  CHECK(source.drain(&session, 1.0) == 61);  // frames at t ≤ 1 s
  source.setReplaySpeed(0.25);               // slow motion: 1 s of real time = 0.25 s
  const int n = source.drain(&session, 1.0);
  CHECK(n >= 14);
  CHECK(n <= 16);
  source.seek(8.0);  // scrub: resumes 2 s before the target so the plots have a lead-in
  source.drain(&session, 0.0);
  CHECK(source.replayPosition() == doctest::Approx(8.0));
  CHECK(session.timeS() == doctest::Approx(8.0).epsilon(0.01));
  CHECK(session.series(0).size() <= 121);
  source.setReplayPaused(true);
  CHECK(source.drain(&session, 1.0) == 0);
  source.close();
  fs::remove(path);
}

TEST_CASE("a missing recording is reported, not thrown") {
  SourceControl source;
  SourceRequest r;
  r.kind = SourceKind::Recording;
  r.address = "/nonexistent/romscope.rsrec";
  source.open(r);
  CHECK_FALSE(source.isOpen());
  CHECK(source.status().last_message.find("/nonexistent/romscope.rsrec") != std::string::npos);
}

TEST_CASE("a marker that jumps on its carrier is flagged as a slip, the steady frames are not") {
  ExamSession session;
  ExamSimulator sim(exam());
  SimFrame f;
  const auto feed = [&](double dx_mm) {
    REQUIRE(sim.next(&f));
    TrackerFrame frame = trackerFrameFromSim(f, static_cast<std::int64_t>(f.time_s * 1e9));
    // the distal carrier's first marker (the stray nearest where it was: a Polaris reports its
    // strays in no fixed order), moved along x
    Eigen::Vector3d was = Eigen::Vector3d::Constant(1e9);
    for (const auto& m : session.markers())
      if (m.carrier == 1 && m.marker == 0) was = m.position_mm;
    int nearest = -1;
    double best = 20;  // mm: a 60 Hz frame moves a marker far less
    for (int s = 0; s < frame.stray_count; ++s) {
      const auto& m = frame.strays[static_cast<std::size_t>(s)];
      const double d = (Eigen::Vector3d(m.x_mm, m.y_mm, m.z_mm) - was).norm();
      if (d < best) best = d, nearest = s;
    }
    if (dx_mm != 0) REQUIRE(nearest >= 0);
    if (nearest >= 0) frame.strays[static_cast<std::size_t>(nearest)].x_mm += dx_mm;
    session.process(frame);
  };
  for (int i = 0; i < 40; ++i) feed(0);  // the still start: a level of recent residuals
  CHECK_FALSE(session.carriers()[1].slipped);
  feed(5.0);
  REQUIRE(session.carriers()[1].valid);
  CHECK(session.carriers()[1].rms_mm > 1.0);
  CHECK(session.carriers()[1].slipped);
  CHECK_FALSE(session.carriers()[0].slipped);
  feed(0);  // back in place: the slipped frame did not raise the level
  CHECK_FALSE(session.carriers()[1].slipped);
  feed(5.0);
  CHECK(session.carriers()[1].slipped);
}
