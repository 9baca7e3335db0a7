// TRC files as OpenSim writes and reads them: repeated tabs between header fields, CRLF,
// trailing tabs, no blank line before the data, labels with spaces and dots, 0 0 0 as a gap.
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/trc.h"
#include "input_error_capture.h"

using romscope::parseTrc;
using romscope::TrcData;

namespace {

// The header OpenSim's TRCFileAdapter writes: the values line separated by double tabs.
const std::string kOpenSim =
    "PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "100\t\t100\t\t2\t\t3\t\tm\t\t100\t\t1\t\t2\n"
    "Frame#\tTime\tR.ASIS\t\t\tL ASIS\t\t\tSacrum.1\t\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\t\n"
    "1\t0\t0.1\t0.2\t0.3\t0\t0\t0\t1\t1\t1\n"
    "2\t0.01\t0.11\t0.21\t0.31\t\t\t\t1.1\t1.1\t1.1\n";

std::string crlf(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

void checkWalk(const TrcData& d) {
  CHECK(d.data_rate_hz == 100.0);
  CHECK(d.camera_rate_hz == 100.0);
  REQUIRE(d.labels == std::vector<std::string>{"R.ASIS", "L ASIS", "Sacrum.1"});
  REQUIRE(d.frameCount() == 2);
  CHECK(d.marker(0, 0)[0] == doctest::Approx(100.0));  // m → mm
  CHECK(d.marker(1, 2)[2] == doctest::Approx(1100.0));
  CHECK_FALSE(d.present(0, 1));  // 0 0 0
  CHECK_FALSE(d.present(1, 1));  // empty cells
  CHECK(d.zero_gaps == 1);
}

}  // namespace

TEST_CASE("OpenSim's double-tabbed header values, no blank line, trailing tabs") {
  checkWalk(parseTrc(kOpenSim, "walk.trc"));
}

TEST_CASE("the same with CRLF line ends") {
  checkWalk(parseTrc(crlf(kOpenSim), "walk.trc"));
}

TEST_CASE("double tabs in the keys line too, and trailing tabs on both header lines") {
  std::string text = kOpenSim;
  const std::string keys =
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  const std::string doubled =
      "DataRate\t\tCameraRate\t\tNumFrames\t\tNumMarkers\t\tUnits\t\tOrigDataRate\t\t"
      "OrigDataStartFrame\t\tOrigNumFrames\t\t\n";
  text.replace(text.find(keys), keys.size(), doubled);
  const std::string end_of_values = "\t\t2\nFrame#";
  text.replace(text.find(end_of_values), end_of_values.size(), "\t\t2\t\t\nFrame#");
  checkWalk(parseTrc(text, "walk.trc"));
}

TEST_CASE("single tabs with one value left empty still report that value as missing") {
  const std::string text =
      "PathFileType\t4\t(X/Y/Z)\tw.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
      "100\t\t1\t1\tmm\n"
      "Frame#\tTime\ta\n"
      "\t\tX1\tY1\tZ1\n"
      "1\t0\t1\t2\t3\n";
  const std::string e = romscope::test::errorOf([&] { parseTrc(text, "w.trc"); });
  CHECK(e.find("w.trc:3: header value for CameraRate is missing") != std::string::npos);
}
