// A marker file cut short (a copy stopped at 60 %) never passes as whole: the C3D and TRC readers
// refuse it with both counts, or read its whole frames with allow_truncated and say so.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>

#include "core/io/c3d.h"
#include "core/io/marker_file.h"
#include "core/io/trc.h"
#include "input_error_capture.h"

using namespace romscope;
using romscope::test::errorOf;

namespace {

TrcData motion(std::size_t frames) {
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = 120;
  t.labels = {"a", "b", "c"};
  for (std::size_t f = 0; f < frames; ++f) {
    t.frame_numbers.push_back(static_cast<long>(f + 1));
    t.times_s.push_back(static_cast<double>(f) / 120.0);
    for (int k = 0; k < 9; ++k) t.coords_mm.push_back(100.0 + std::sin(0.01 * double(f) + k));
  }
  return t;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a C3D cut to 60 % is refused with both counts, or read with allow_truncated") {
  const std::string whole = formatC3d(motion(960), "cut.c3d");
  const std::string cut = whole.substr(0, whole.size() * 6 / 10);
  const TrcData read = parseC3d(cut, "cut.c3d", {.allow_truncated = true});
  REQUIRE(read.frameCount() > 0);
  REQUIRE(read.frameCount() < 960);
  CHECK(read.header_frames == 960);
  const std::string held = std::to_string(read.frameCount());
  CHECK(contains(errorOf([&] { parseC3d(cut, "cut.c3d"); }),
                 "cut.c3d: is truncated: the header says 960 frames, the file holds " + held));
  CHECK(contains(truncationWarning(read, "cut.c3d"),
                 "the header says 960 frames, the file holds " + held));
  // whole: no warning, no header count
  const TrcData full = parseC3d(whole, "whole.c3d");
  CHECK(full.frameCount() == 960);
  CHECK(full.header_frames == 0);
  CHECK(truncationWarning(full, "whole.c3d").empty());
}

TEST_CASE("a TRC cut short: the same message, the same option") {
  const std::string whole = formatTrc(motion(100), "cut.trc");
  const std::string cut = whole.substr(0, whole.rfind('\n', whole.size() / 2) + 1);
  const TrcData read = parseTrc(cut, "cut.trc", {.allow_truncated = true});
  REQUIRE(read.frameCount() < 100);
  CHECK(read.header_frames == 100);
  CHECK(contains(errorOf([&] { parseTrc(cut, "cut.trc"); }),
                 "is truncated: the header says 100 frames, the file holds " +
                     std::to_string(read.frameCount())));
}

TEST_CASE("readMarkerFile passes the option to either reader") {
  const auto dir = std::filesystem::temp_directory_path() / "romscope_truncated_io";
  std::filesystem::create_directories(dir);
  const std::string whole = formatC3d(motion(960), "cut.c3d");
  {
    std::ofstream out(dir / "cut.c3d", std::ios::binary);
    out << whole.substr(0, whole.size() * 6 / 10);
  }
  CHECK(contains(errorOf([&] { readMarkerFile(dir / "cut.c3d"); }), "the header says 960"));
  CHECK(readMarkerFile(dir / "cut.c3d", {.allow_truncated = true}).header_frames == 960);
  std::filesystem::remove_all(dir);
}
