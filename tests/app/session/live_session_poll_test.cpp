// LiveSession driven by a frame loop (start / poll / stop, the visualiser's door) and its
// recording through RecordingWriterThread: poll() never waits, every frame handed on lands on
// disk in order, stop() hands on and records what was still queued, and the visualiser's
// SourceControl records through the same session. Waits are events with deadlines.
#include <atomic>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "app/session/exam_session.h"
#include "app/session/live_session.h"
#include "app/session/source_control.h"
#include "core/io/recording.h"
#include "tests/support/wait_until.h"

namespace fs = std::filesystem;
using namespace romscope;
using namespace romscope::app;
using romscope::test::waitUntil;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("romscope_session_poll_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove(path);
  return path;
}

// A tracker whose frames the test lets out one by one (released), numbered 1, 2, …; nothing
// comes until then. produced counts the frames it handed to the acquisition thread.
struct Gate {
  std::atomic<int> released{0};
  std::atomic<int> produced{0};
};

class GatedSource : public FrameSource {
 public:
  explicit GatedSource(std::shared_ptr<Gate> gate) : gate_(std::move(gate)) {}
  void open() override {}
  bool poll(TrackerFrame* frame) override {
    const int n = gate_->produced.load();
    if (n >= gate_->released.load()) return false;
    *frame = TrackerFrame{};
    frame->device_frame = static_cast<std::uint32_t>(n + 1);
    frame->host_time_ns = static_cast<std::int64_t>(n + 1) * 16'666'667;
    frame->stray_count = 1;
    gate_->produced.store(n + 1);
    return true;
  }
  void close() override {}
  std::string describe() const override { return "gated test tracker"; }
  void sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                      std::uint64_t* resyncs) const override {
    *crc = *timeouts = *resyncs = 0;
  }

 private:
  std::shared_ptr<Gate> gate_;
};

DeviceSource gated(const std::shared_ptr<Gate>& gate) {
  DeviceSource device;
  device.factory = [gate] { return std::make_unique<GatedSource>(gate); };
  device.description = "gated test tracker";
  return device;
}

// frames 1..n, 10 ms apart
Recording recordingOf(int n) {
  Recording r;
  r.header.device = "test";
  for (int i = 1; i <= n; ++i) {
    TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(i);
    f.host_time_ns = static_cast<std::int64_t>(i) * 10'000'000;
    r.frames.push_back(f);
  }
  return r;
}

// Polls (as a frame loop would) until `frames` frames were handed on, or the deadline.
bool pollUntil(LiveSession& session, const LiveSessionHooks& hooks, std::uint64_t frames) {
  return waitUntil([&] {
    session.poll(hooks);
    return session.framesDelivered() >= frames;
  });
}

}  // namespace

TEST_CASE("LiveSession::poll returns at once when nothing is queued, and never ends for that") {
  const auto gate = std::make_shared<Gate>();
  LiveSession session(gated(gate), {});
  session.start();
  // polled on another thread: a poll that waited for a frame would never come back
  std::atomic<bool> returned{false};
  PollResult result;
  std::thread frame_loop([&] {
    for (int i = 0; i < 100; ++i) result = session.poll({});
    returned.store(true);
  });
  const bool came_back = waitUntil([&] { return returned.load(); });
  if (!came_back) gate->released.store(1'000'000);  // let a blocked poll go, then fail
  frame_loop.join();
  CHECK(came_back);
  CHECK(result.frames == 0);
  CHECK_FALSE(result.ended);
  CHECK(session.running());
  CHECK(session.framesDelivered() == 0);
  session.stop({});
  CHECK_FALSE(session.running());
}

TEST_CASE("LiveSession::poll hands on what is queued, in order; stop() hands on the rest") {
  const fs::path rec = scratch("gated.rsrec");
  const auto gate = std::make_shared<Gate>();
  LiveSessionOptions options;
  options.record_path = rec.string();
  LiveSession session(gated(gate), options);
  std::vector<std::uint32_t> seen;
  LiveSessionHooks hooks;
  hooks.frame = [&](const TrackerFrame& f) { seen.push_back(f.device_frame); };
  session.start();
  gate->released.store(40);
  REQUIRE(pollUntil(session, hooks, 40));
  CHECK(session.recordingNow());
  // the producer is ahead when the stop comes: 25 frames queued that no poll has taken
  gate->released.store(65);
  REQUIRE(waitUntil([&] { return gate->produced.load() == 65; }));
  REQUIRE(waitUntil([&] { return session.acquisition().counters().frames == 65; }));
  session.stop(hooks);
  REQUIRE(seen.size() == 65);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i] == i + 1);
  // stop() flushed and closed the writer thread's file: every frame handed on is on disk
  CHECK_FALSE(session.recordingNow());
  CHECK(session.recording());  // it wrote one (measure --subject keeps it with the exam)
  CHECK(session.recordedFrames() == 65);
  CHECK(session.recordingLost() == 0);
  const Recording recording = readRecording(rec);
  REQUIRE(recording.frames.size() == 65);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(recording.frames[i].device_frame == seen[i]);
  CHECK(recording.header.device.find("gated test tracker") != std::string::npos);
  CHECK(session.poll(hooks).frames == 0);  // ended: nothing more
}

TEST_CASE("LiveSession: a recording started while polling holds the frames from then on") {
  const fs::path rec = scratch("started.rsrec");
  const auto gate = std::make_shared<Gate>();
  LiveSession session(gated(gate), {});
  session.start();
  gate->released.store(10);
  REQUIRE(pollUntil(session, {}, 10));
  session.startRecording(rec.string());
  gate->released.store(30);
  REQUIRE(pollUntil(session, {}, 30));
  const RecordingSummary summary = session.stopRecording();
  CHECK(summary.path == rec.string());
  CHECK(summary.written == 20);
  CHECK(summary.lost == 0);
  CHECK(summary.error.empty());
  const Recording recording = readRecording(rec);
  REQUIRE(recording.frames.size() == 20);
  CHECK(recording.frames.front().device_frame == 11);
  CHECK(recording.frames.back().device_frame == 30);
  session.stop({});
}

TEST_CASE("LiveSession: a replay on the frame loop's clock plays to its play head and seeks") {
  LiveSession session(recordingOf(100), "recording test", {});
  REQUIRE(session.player());
  int jumps = 0;
  std::uint32_t last = 0;
  LiveSessionHooks hooks;
  hooks.frame = [&](const TrackerFrame& f) { last = f.device_frame; };
  hooks.discontinuity = [&] { ++jumps; };
  session.start();
  CHECK(session.poll(hooks, 0.0).frames == 1);  // the first frame is due at once
  CHECK(session.poll(hooks, 0.5).frames == 50);
  CHECK(last == 51);
  session.player()->seek(0.9, 0.2);  // back to 0.7 s: the frames after it again
  const PollResult after = session.poll(hooks, 0.0);
  CHECK(jumps == 1);
  CHECK(after.frames == 21);
  CHECK(last == 91);
  CHECK(session.poll(hooks, 5.0).frames == 9);
  CHECK_FALSE(session.poll(hooks, 1.0).ended);  // the end of a scrubbable replay is not a stop
  CHECK_THROWS(session.run({}));                // a frame-loop replay is polled, not run
}

TEST_CASE("SourceControl records the emulator through its live session, off the UI thread") {
  const fs::path rec = scratch("source_control.rsrec");
  SourceControl source;
  SourceRequest request;  // the built-in emulator
  source.open(request);
  REQUIRE(source.isOpen());
  ExamSession exam;
  REQUIRE(waitUntil([&] {
    source.drain(&exam, 0.016);
    return source.status().state == AcquisitionState::Tracking;
  }));
  source.startRecording(rec.string());
  REQUIRE(source.recording());
  std::uint64_t drained = 0;
  REQUIRE(waitUntil([&] {
    drained += static_cast<std::uint64_t>(source.drain(&exam, 0.016));
    return drained >= 30;
  }));
  source.stopRecording();
  CHECK_FALSE(source.recording());
  CHECK(source.status().last_message.find("recorded") != std::string::npos);
  CHECK(readRecording(rec).frames.size() == drained);
  source.close();
  CHECK_FALSE(source.isOpen());
}
