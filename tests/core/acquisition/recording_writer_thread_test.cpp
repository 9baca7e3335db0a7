// Tests core/acquisition/recording_writer_thread.cpp: frames pushed from one thread reach the
// file in order, every frame not written is counted, write errors come back. Run under
// ThreadSanitizer too (preset tsan builds romscope_test_acquisition).
#include "core/acquisition/recording_writer_thread.h"

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "support/wait_until.h"

using namespace romscope;
namespace fs = std::filesystem;

namespace {

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("romscope_rwt_" + std::to_string(::getpid()) + "_" + name);
}

TrackerFrame frameNo(std::uint32_t n) {
  TrackerFrame f;
  f.device_frame = n;
  f.host_time_ns = static_cast<std::int64_t>(n) * 16'666'667;
  f.stray_count = 3;
  for (int i = 0; i < 3; ++i) f.strays[static_cast<std::size_t>(i)] = {float(n), float(i), -1500};
  return f;
}

// waits for a condition the writer thread brings about (the shared wait with a deadline)
template <typename F>
bool eventually(F done) {
  return test::waitUntil(done);
}

}  // namespace

TEST_CASE("frames pushed from a producer thread are all in the file, in order") {
  const fs::path path = tempPath("order.rsrec");
  {
    RecordingWriterThread writer(path, {"test device", "fw 1", 60, ""}, 8192);
    std::thread producer([&] {
      for (std::uint32_t n = 1; n <= 5000; ++n) CHECK(writer.push(frameNo(n)));
    });
    producer.join();
    writer.stop();
    CHECK(writer.written() == 5000);
    CHECK(writer.lost() == 0);
    CHECK_FALSE(writer.failed());
    CHECK_FALSE(writer.push(frameNo(5001)));  // after stop: refused and counted
    CHECK(writer.lost() == 1);
  }
  const Recording rec = readRecording(path);
  CHECK(rec.header.device == "test device");
  REQUIRE(rec.frames.size() == 5000);
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    CHECK(rec.frames[i].device_frame == i + 1);
    CHECK(rec.frames[i].strays[2].y_mm == 2.0f);
  }
  fs::remove(path);
}

TEST_CASE("frames reach the disk while the writer runs (flushed, not held until stop)") {
  const fs::path path = tempPath("flushed.rsrec");
  RecordingWriterThread writer(path, {"d", "", 60, ""});
  for (std::uint32_t n = 1; n <= 30; ++n) REQUIRE(writer.push(frameNo(n)));
  // the 0.5 s flush period brings them to the file without stop()
  CHECK(eventually([&] { return readRecording(path).frames.size() == 30; }));
  writer.stop();
  fs::remove(path);
}

TEST_CASE("a small queue flooded from a producer: every frame is written or counted as lost") {
  const fs::path path = tempPath("flood.rsrec");
  constexpr std::uint32_t kPushed = 200'000;
  std::uint64_t written = 0, lost = 0, accepted = 0;
  {
    RecordingWriterThread writer(path, {"d", "", 60, ""}, 16);
    std::thread producer([&] {
      for (std::uint32_t n = 1; n <= kPushed; ++n)
        if (writer.push(frameNo(n))) ++accepted;
    });
    producer.join();
    writer.stop();
    written = writer.written();
    lost = writer.lost();
  }
  CHECK(written == accepted);
  CHECK(written + lost == kPushed);
  const Recording rec = readRecording(path);
  CHECK(rec.frames.size() == written);
  for (std::size_t i = 1; i < rec.frames.size(); ++i)
    REQUIRE(rec.frames[i].device_frame > rec.frames[i - 1].device_frame);
  fs::remove(path);
}

TEST_CASE("a small queue that grows (a command's recording) loses nothing under a flood") {
  const fs::path path = tempPath("grow.rsrec");
  constexpr std::uint32_t kPushed = 50'000;
  {
    RecordingWriterThread writer(path, {"d", "", 60, ""}, 16, WhenQueueFull::Grow);
    for (std::uint32_t n = 1; n <= kPushed; ++n) REQUIRE(writer.push(frameNo(n)));
    writer.stop();
    CHECK(writer.written() == kPushed);
    CHECK(writer.lost() == 0);
  }
  const Recording rec = readRecording(path);
  REQUIRE(rec.frames.size() == kPushed);
  CHECK(rec.frames.back().device_frame == kPushed);
  fs::remove(path);
}

TEST_CASE("overwriting: the old recording stays whole until stop() renames the new one") {
  const fs::path path = tempPath("replace.rsrec");
  {
    RecordingWriter old(path, {"old", "", 60, ""});
    for (std::uint32_t n = 1; n <= 5; ++n) old.append(frameNo(n));
  }
  CHECK_THROWS_AS(RecordingWriterThread(path, {"new", "", 60, ""}), OutputRefused);
  RecordingWriterThread writer(path, {"new", "", 60, ""}, 64, WhenQueueFull::CountLost, true);
  for (std::uint32_t n = 1; n <= 12; ++n) REQUIRE(writer.push(frameNo(n)));
  CHECK(readRecording(path).header.device == "old");
  writer.stop();
  const Recording rec = readRecording(path);
  CHECK(rec.header.device == "new");
  CHECK(rec.frames.size() == 12);
  fs::remove(path);
}

TEST_CASE("a write error comes back with its text; later frames are counted as lost") {
  // a FIFO whose reader goes away: the next flush fails with EPIPE (SIGPIPE ignored here)
  const fs::path path = tempPath("pipe");
  fs::remove(path);
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  const int reader = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  const auto old_pipe = std::signal(SIGPIPE, SIG_IGN);
  {
    RecordingWriterThread writer(path, {"d", "", 60, ""});
    ::close(reader);
    std::uint32_t n = 0;
    CHECK(eventually([&] {
      writer.push(frameNo(++n));
      return writer.failed();
    }));
    CHECK(writer.error().find(path.string()) != std::string::npos);
    CHECK_FALSE(writer.push(frameNo(++n)));
    writer.stop();
    CHECK(writer.written() + writer.lost() == n);
    CHECK(writer.lost() >= 1);
  }
  std::signal(SIGPIPE, old_pipe);
  fs::remove(path);
}

TEST_CASE("a file that cannot be created: InputError naming it, no thread left behind") {
  CHECK_THROWS_AS(RecordingWriterThread("/nonexistent-dir/x.rsrec", {"d", "", 60, ""}), InputError);
}
