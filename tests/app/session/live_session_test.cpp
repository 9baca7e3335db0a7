// LiveSession against the built-in emulator (a pty, driven like a real tracker) and against a
// replayed recording: every way of stopping ends the loop alike, the recording holds every frame
// handed on, and the signal handlers that were there before come back on every way out.
#include "app/session/live_session.h"

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "core/io/recording.h"

namespace fs = std::filesystem;
using namespace romscope;
using namespace romscope::app;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("romscope_session_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

DeviceSource emulator() {
  DeviceSpec spec;
  spec.device = "sim";
  return openDevice(spec);
}

// A handler of the test's own, so a restored one can be told from the default.
volatile std::sig_atomic_t g_test_handler_calls = 0;
extern "C" void testHandler(int) {
  g_test_handler_calls = g_test_handler_calls + 1;
}

struct TestHandlers {
  struct sigaction old_int {
  }, old_term{};
  TestHandlers() {
    struct sigaction a {};
    a.sa_handler = testHandler;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int);
    sigaction(SIGTERM, &a, &old_term);
  }
  ~TestHandlers() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

bool handlerIsTests(int signal_number) {
  struct sigaction now {};
  sigaction(signal_number, nullptr, &now);
  return now.sa_handler == testHandler;
}

// frames 1..n, 10 ms apart, two strays each: a recording to replay
fs::path writeRecording(const std::string& name, int n) {
  const fs::path path = scratch(name);
  fs::remove(path);
  RecordingHeader header;
  header.device = "test";
  RecordingWriter writer(path, header);
  for (int i = 1; i <= n; ++i) {
    TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(i);
    f.host_time_ns = static_cast<std::int64_t>(i) * 10'000'000;
    f.stray_count = 2;
    writer.append(f);
  }
  writer.close();
  return path;
}

DeviceSource replayOf(const fs::path& path) {
  DeviceSpec spec;
  spec.device = path.string();
  spec.replay_speed = 0;  // as fast as it reads
  return openDevice(spec);
}

}  // namespace

TEST_CASE("LiveSession: a stop request ends the run; the recording holds every frame handed on") {
  const fs::path rec = scratch("requested.rsrec");
  fs::remove(rec);
  LiveSessionOptions options;
  options.record_path = rec.string();
  LiveSession session(emulator(), options);
  std::vector<std::uint32_t> seen;
  bool first = false;
  LiveSessionHooks hooks;
  hooks.first_frame = [&](const TrackerFrame&) { first = seen.empty(); };
  hooks.frame = [&](const TrackerFrame& f) {
    seen.push_back(f.device_frame);
    if (seen.size() == 30) session.requestStop();
  };
  CHECK(session.run(hooks) == StopReason::Requested);
  CHECK(first);
  REQUIRE(seen.size() >= 30);  // and whatever was still queued at the stop
  CHECK(session.framesDelivered() == seen.size());
  CHECK(session.identity().serial.find("P6-") != std::string::npos);  // from Connected
  const Recording recording = readRecording(rec);
  REQUIRE(recording.frames.size() == seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(recording.frames[i].device_frame == seen[i]);
  CHECK(recording.header.device.find("S/N P6-") != std::string::npos);
}

TEST_CASE("LiveSession: SIGINT and SIGTERM stop it alike, and the previous handlers come back") {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    CAPTURE(signal_number);
    const TestHandlers mine;
    const fs::path rec = scratch("signal.rsrec");
    fs::remove(rec);
    LiveSessionOptions options;
    options.record_path = rec.string();
    options.overwrite = true;
    LiveSession session(emulator(), options);
    std::size_t frames = 0;
    bool guarded = false;
    LiveSessionHooks hooks;
    hooks.frame = [&](const TrackerFrame&) {
      if (++frames != 10) return;
      guarded = !handlerIsTests(signal_number);
      std::raise(signal_number);
    };
    g_test_handler_calls = 0;
    CHECK(session.run(hooks) == StopReason::Signal);
    CHECK(guarded);
    CHECK(g_test_handler_calls == 0);  // the session's handler took it, not the test's
    CHECK(handlerIsTests(SIGINT));
    CHECK(handlerIsTests(SIGTERM));
    CHECK(readRecording(rec).frames.size() == frames);
  }
}

TEST_CASE("SignalGuard: an exception out of a session still restores the previous handlers") {
  const TestHandlers mine;
  {
    LiveSession session(emulator(), {});
    LiveSessionHooks hooks;
    hooks.frame = [](const TrackerFrame&) {
      CHECK_FALSE(handlerIsTests(SIGTERM));
      throw InputError("hook", "thrown from the frame loop");
    };
    CHECK_THROWS_AS(session.run(hooks), InputError);
  }
  CHECK(handlerIsTests(SIGINT));
  CHECK(handlerIsTests(SIGTERM));
  try {
    const SignalGuard guard;
    CHECK_FALSE(handlerIsTests(SIGINT));
    throw std::runtime_error("leaving the scope");
  } catch (const std::runtime_error&) {
  }
  CHECK(handlerIsTests(SIGINT));
  CHECK(handlerIsTests(SIGTERM));
}

TEST_CASE("LiveSession: the end of a replayed recording and --seconds stop it the same way") {
  const fs::path source = writeRecording("source.rsrec", 120);
  {
    const fs::path copy = scratch("copy.rsrec");
    fs::remove(copy);
    LiveSessionOptions options;
    options.record_path = copy.string();
    LiveSession session(replayOf(source), options);
    CHECK(session.run({}) == StopReason::EndOfSource);
    CHECK(session.framesDelivered() == 120);
    CHECK(readRecording(copy).frames.size() == 120);
  }
  {
    LiveSessionOptions options;
    options.seconds = 0.505;  // frames 1..51 are within 0.505 s of the first
    LiveSession session(replayOf(source), options);
    std::uint32_t last = 0;
    LiveSessionHooks hooks;
    hooks.frame = [&](const TrackerFrame& f) { last = f.device_frame; };
    CHECK(session.run(hooks) == StopReason::Seconds);
    CHECK(last == 51);
    CHECK(session.framesDelivered() == 51);
  }
}

TEST_CASE("LiveSession: a device that is not there ends the run at once, nothing delivered") {
  DeviceSpec spec;
  spec.device = "/dev/romscope-no-such-port";
  LiveSession session(openDevice(spec), {});
  std::string error;
  LiveSessionHooks hooks;
  hooks.event = [&](const AcquisitionEvent& e) {
    if (e.kind == AcquisitionEvent::Kind::Error) error = e.text;
  };
  CHECK(session.run(hooks) == StopReason::NoDevice);
  CHECK(error.find("/dev/romscope-no-such-port") != std::string::npos);
  CHECK_FALSE(session.tracked());
}
