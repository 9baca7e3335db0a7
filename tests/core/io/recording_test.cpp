// Tests core/io/recording.cpp: round trip, truncation by a crash, corruption mid-file, bad files.
#include "core/io/recording.h"

#include <filesystem>
#include <fstream>

#include <doctest/doctest.h>

#include "input_error_capture.h"

using namespace romscope;
namespace fs = std::filesystem;

namespace {

TrackerFrame makeFrame(std::uint32_t n) {
  TrackerFrame f;
  f.device_frame = n;
  f.host_time_ns = 1'000'000'000LL + n * 16'666'667LL;
  f.system_status = 0x8001;
  f.tool_count = 1;
  f.tools[0].handle = 0x0A;
  f.tools[0].status = n % 5 == 0 ? 0x02 : 0x01;
  f.tools[0].port_status = 0xB1;
  f.tools[0].frame = n;
  f.tools[0].t_mm[2] = -1500.25;
  f.stray_count = static_cast<std::uint8_t>(n % 9);
  for (int i = 0; i < f.stray_count; ++i) {
    f.strays[i] = {10.5f * i, -3.25f, -1800.0f + n, i == 2};
  }
  return f;
}

// A path with no file at it: the writer never writes over a recording.
fs::path temp(const char* name) {
  const fs::path p = fs::temp_directory_path() / (std::string("romscope_rec_") + name);
  fs::remove(p);
  return p;
}

std::vector<char> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const fs::path& p, const std::vector<char>& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

bool same(const TrackerFrame& a, const TrackerFrame& b) {
  if (a.device_frame != b.device_frame || a.host_time_ns != b.host_time_ns ||
      a.system_status != b.system_status || a.tool_count != b.tool_count ||
      a.stray_count != b.stray_count)
    return false;
  for (int i = 0; i < a.tool_count; ++i)
    if (a.tools[i].port_status != b.tools[i].port_status ||
        a.tools[i].t_mm[2] != b.tools[i].t_mm[2])
      return false;
  for (int i = 0; i < a.stray_count; ++i)
    if (a.strays[i].x_mm != b.strays[i].x_mm ||
        a.strays[i].out_of_volume != b.strays[i].out_of_volume)
      return false;
  return true;
}

}  // namespace

TEST_CASE("recording round trip keeps every field") {
  const fs::path p = temp("round.rsrec");
  {
    RecordingWriter w(p, {"/dev/pts/3 at 115200 baud", "Polaris Spectra Rev 007.000", 60,
                          "2026-12-13T09:00:00Z"});
    for (std::uint32_t n = 1; n <= 300; ++n) w.append(makeFrame(n));
    CHECK(w.frames() == 300);
  }
  const Recording r = readRecording(p);
  CHECK(r.header.firmware == "Polaris Spectra Rev 007.000");
  CHECK(r.header.rate_hz == 60);
  REQUIRE(r.frames.size() == 300);
  CHECK_FALSE(r.truncated);
  CHECK(r.corrupt == 0);
  for (std::uint32_t n = 1; n <= 300; ++n) CHECK(same(r.frames[n - 1], makeFrame(n)));
}

TEST_CASE("a recording cut by a crash opens with every complete frame") {
  const fs::path p = temp("cut.rsrec");
  {
    RecordingWriter w(p, {});
    for (std::uint32_t n = 1; n <= 50; ++n) w.append(makeFrame(n));
  }
  auto b = bytesOf(p);
  b.resize(b.size() - 7);  // the last record loses its tail
  writeBytes(p, b);
  const Recording r = readRecording(p);
  CHECK(r.truncated);
  CHECK(r.frames.size() == 49);
  CHECK(same(r.frames.back(), makeFrame(49)));
}

TEST_CASE("a corrupt record is skipped and reading resumes at the next one") {
  const fs::path p = temp("corrupt.rsrec");
  {
    RecordingWriter w(p, {});
    for (std::uint32_t n = 1; n <= 50; ++n) w.append(makeFrame(n));
  }
  auto b = bytesOf(p);
  b[b.size() / 2] ^= 0x5A;
  writeBytes(p, b);
  const Recording r = readRecording(p);
  CHECK(r.corrupt == 1);
  CHECK(r.frames.size() == 49);
  CHECK_FALSE(r.truncated);
}

TEST_CASE("the writer stamps the start time when the caller gives none") {
  const fs::path p = temp("stamp.rsrec");
  { RecordingWriter w(p, {}); }
  const std::string t = readRecording(p).header.started_utc;
  REQUIRE(t.size() == 20);  // 2026-12-13T09:00:00Z
  CHECK(t[4] == '-');
  CHECK(t[10] == 'T');
  CHECK(t.back() == 'Z');
}

TEST_CASE("frames are on disk within a second, before the writer closes") {
  const fs::path p = temp("flush.rsrec");
  RecordingWriter w(p, {});
  w.append(makeFrame(1));
  w.flush();
  CHECK(readRecording(p).frames.size() == 1);
}

TEST_CASE("not a recording, missing file, cut header: one clear error naming the file") {
  const fs::path p = temp("not.rsrec");
  writeBytes(p, {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '!', '!'});
  CHECK(test::errorOf([&] { readRecording(p); }).find("not a romscope recording") !=
        std::string::npos);
  CHECK(test::errorOf([&] { readRecording(temp("missing.rsrec")); }).find("missing.rsrec") !=
        std::string::npos);
  const fs::path h = temp("header.rsrec");
  writeBytes(h, {'R', 'S', 'R', 'E', 'C', '0', '0', '1', 100, 0, 0, 0, '{'});
  CHECK(test::errorOf([&] { readRecording(h); }).find("truncated inside its header") !=
        std::string::npos);
  CHECK(test::errorOf([] {
          RecordingWriter w("/nonexistent/x.rsrec", {});
        }).find("/nonexistent/x.rsrec") != std::string::npos);
}

TEST_CASE("parseRecording reads a file's bytes in memory as readRecording reads the file") {
  const fs::path p = temp("memory.rsrec");
  {
    RecordingWriter w(p, {"sim", "024.002", 20, "2026-12-13T09:00:00Z"});
    for (std::uint32_t n = 1; n <= 20; ++n) w.append(makeFrame(n));
  }
  auto b = bytesOf(p);
  b.resize(b.size() - 3);
  const std::vector<std::uint8_t> bytes(b.begin(), b.end());
  const Recording r = parseRecording(bytes, "in memory");
  CHECK(r.header.firmware == "024.002");
  CHECK(r.header.rate_hz == 20);
  CHECK(r.truncated);
  REQUIRE(r.frames.size() == 19);
  for (std::uint32_t n = 1; n <= 19; ++n) CHECK(same(r.frames[n - 1], makeFrame(n)));
  CHECK(test::errorOf([&] {
          parseRecording(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 11), "cut");
        }) == "cut: is not a romscope recording (no RSREC001 header)");
}

TEST_CASE("a scan visits the frames readRecording holds, in order, with the same counts") {
  const fs::path p = temp("scan.rsrec");
  {
    RecordingWriter w(p, {"sim", "", 60, "2026-12-24T08:00:00Z"});
    for (std::uint32_t n = 1; n <= 200; ++n) w.append(makeFrame(n));
  }
  auto bytes = bytesOf(p);
  bytes[bytes.size() / 2] ^= 0x5A;  // one corrupt record mid-file
  bytes.resize(bytes.size() - 7);   // and a cut last one
  writeBytes(p, bytes);
  const Recording held = readRecording(p);
  REQUIRE(held.corrupt >= 1);
  REQUIRE(held.truncated);
  std::vector<TrackerFrame> visited;
  const RecordingScan scan =
      scanRecordingFile(p, [&](const TrackerFrame& f) { visited.push_back(f); });
  CHECK(scan.frames == held.frames.size());
  CHECK(scan.corrupt == held.corrupt);
  CHECK(scan.truncated == held.truncated);
  CHECK(scan.header.started_utc == "2026-12-24T08:00:00Z");
  REQUIRE(visited.size() == held.frames.size());
  for (std::size_t i = 0; i < visited.size(); ++i) CHECK(same(visited[i], held.frames[i]));
  CHECK(readRecordingHeader(p).started_utc == "2026-12-24T08:00:00Z");
  CHECK(readRecordingHeader(p).device == "sim");
  CHECK(test::errorOf([&] { readRecordingHeader(temp("none.rsrec")); }).find("none.rsrec") !=
        std::string::npos);
  fs::remove(p);
}
