#include "core/io/trc.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "input_error_capture.h"

using romscope::InputError;
using romscope::parseTrc;
using romscope::TrcData;

namespace {

const std::string kKeys =
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n";

// A TRC header for the given labels, followed by the given data rows (joined with '\n').
std::string trcText(const std::vector<std::string>& labels, int num_frames,
                    const std::vector<std::string>& rows, const std::string& units = "mm",
                    int num_markers = -1) {
  if (num_markers < 0) num_markers = static_cast<int>(labels.size());
  std::string s = "PathFileType\t4\t(X/Y/Z)\ttest.trc\n" + kKeys;
  s += "60\t60\t" + std::to_string(num_frames) + "\t" + std::to_string(num_markers) + "\t" + units +
       "\t60\t1\t" + std::to_string(num_frames) + "\n";
  s += "Frame#\tTime";
  for (const auto& l : labels) s += "\t" + l + "\t\t";
  s += "\n\t";
  for (std::size_t i = 1; i <= labels.size(); ++i) {
    const std::string n = std::to_string(i);
    s += "\tX" + n + "\tY" + n + "\tZ" + n;
  }
  s += "\n\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}

const std::vector<std::string> kTwo = {"a_1", "a_2"};

using romscope::test::errorOf;

std::string parseError(const std::string& text, const std::string& source = "bad.trc") {
  return errorOf([&] { parseTrc(text, source); });
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Line numbers in trcText(): header 1..5, blank 6, rows from 7.
constexpr int kFirstRowLine = 7;
std::string rowLine(int row) {
  return "bad.trc:" + std::to_string(kFirstRowLine + row) + ":";
}

}  // namespace

TEST_CASE("parseTrc reads header, labels, frames and coordinates") {
  const auto d = parseTrc(
      trcText(kTwo, 2, {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.5\t-1.5\t2e1\t+3\t4\t5\t6"}), "x.trc");
  CHECK(d.data_rate_hz == 60.0);
  CHECK(d.camera_rate_hz == 60.0);
  CHECK(d.units == "mm");
  REQUIRE(d.markerCount() == 2);
  CHECK(d.labels[0] == "a_1");
  CHECK(d.labels[1] == "a_2");
  REQUIRE(d.frameCount() == 2);
  CHECK(d.frame_numbers == std::vector<long>{1, 2});
  CHECK(d.times_s == std::vector<double>{0.0, 0.5});
  REQUIRE(d.coords_mm.size() == 12);
  CHECK(d.marker(0, 1)[2] == 6.0);
  CHECK(d.marker(1, 0)[0] == -1.5);
  CHECK(d.marker(1, 0)[1] == 20.0);
  CHECK(d.marker(1, 0)[2] == 3.0);
  CHECK(d.findLabel("a_2") == std::optional<std::size_t>(1));
  CHECK_FALSE(d.findLabel("a_3").has_value());
}

TEST_CASE("parseTrc converts units to mm and keeps the header's unit text") {
  const std::string row = "1\t0\t1\t2\t3\t0.5\t-0.25\t0";
  SUBCASE("m") {
    const auto d = parseTrc(trcText(kTwo, 1, {row}, "m"), "x.trc");
    CHECK(d.units == "m");
    CHECK(d.marker(0, 0)[0] == doctest::Approx(1000.0));
    CHECK(d.marker(0, 0)[2] == doctest::Approx(3000.0));
    CHECK(d.marker(0, 1)[1] == doctest::Approx(-250.0));
  }
  SUBCASE("meters, any case") {
    const auto d = parseTrc(trcText(kTwo, 1, {row}, "Meters"), "x.trc");
    CHECK(d.units == "Meters");
    CHECK(d.marker(0, 0)[1] == doctest::Approx(2000.0));
  }
  SUBCASE("cm") {
    const auto d = parseTrc(trcText(kTwo, 1, {row}, "CM"), "x.trc");
    CHECK(d.marker(0, 0)[1] == doctest::Approx(20.0));
  }
  SUBCASE("millimeters") {
    const auto d = parseTrc(trcText(kTwo, 1, {row}, "millimeters"), "x.trc");
    CHECK(d.marker(0, 0)[1] == 2.0);
  }
  SUBCASE("unknown unit is an error naming it") {
    const std::string e = parseError(trcText(kTwo, 1, {row}, "inches"));
    CHECK(contains(e, "bad.trc:3:"));
    CHECK(contains(e, "inches"));
  }
}

TEST_CASE("missing samples become NaN") {
  const auto d = parseTrc(trcText(kTwo, 3,
                                  {"1\t0\t\t\t\t4\t5\t6", "2\t0.1\t1\t2\t3\tNaN\tNaN\tNaN",
                                   "3\t0.2\t1\t2\t3\tnan\t\tnan"}),
                          "x.trc");
  REQUIRE(d.frameCount() == 3);
  CHECK_FALSE(d.present(0, 0));
  CHECK(std::isnan(d.marker(0, 0)[1]));
  CHECK(std::isnan(d.marker(0, 0)[2]));
  CHECK(d.present(0, 1));
  CHECK(d.present(1, 0));
  CHECK_FALSE(d.present(1, 1));
  CHECK_FALSE(d.present(2, 1));
  CHECK(std::isnan(d.marker(2, 1)[1]));
}

TEST_CASE("missing trailing cells of the last marker are missing, not a width error") {
  // a writer that leaves the last missing marker's cells as empty fields keeps the tabs
  const auto d = parseTrc(trcText(kTwo, 1, {"1\t0\t1\t2\t3\t\t\t"}), "x.trc");
  CHECK_FALSE(d.present(0, 1));
}

TEST_CASE("CRLF line ends, missing trailing tabs on the label line, no blank line") {
  std::string text = "PathFileType\t4\t(X/Y/Z)\tw.trc\r\n" + kKeys.substr(0, kKeys.size() - 1) +
                     "\r\n" +
                     "120\t120\t2\t2\tmm\t120\t1\t2\r\n"
                     "Frame#\tTime\tp_1\t\t\tp_2\r\n"  // no trailing tabs after the last label
                     "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\r\n"
                     "1\t0.000\t1\t2\t3\t4\t5\t6\r\n"
                     "2\t0.008\t1.5\t2\t3\t\t\t\r\n";
  const auto d = parseTrc(text, "w.trc");
  CHECK(d.data_rate_hz == 120.0);
  REQUIRE(d.labels == std::vector<std::string>{"p_1", "p_2"});
  REQUIRE(d.frameCount() == 2);
  CHECK(d.marker(0, 1)[2] == 6.0);
  CHECK(d.marker(1, 0)[0] == 1.5);
  CHECK_FALSE(d.present(1, 1));
  CHECK(d.times_s[1] == doctest::Approx(0.008));
}

TEST_CASE("one extra trailing empty field is tolerated, two are not") {
  const auto d = parseTrc(trcText(kTwo, 1, {"1\t0\t1\t2\t3\t4\t5\t6\t"}), "x.trc");
  CHECK(d.marker(0, 1)[2] == 6.0);
  const std::string e = parseError(trcText(kTwo, 1, {"1\t0\t1\t2\t3\t4\t5\t6\t\t"}));
  CHECK(contains(e, rowLine(0)));
  CHECK(contains(e, "10 fields, expected 8"));
}

TEST_CASE("NumFrames mismatch") {
  const std::string r1 = "1\t0\t1\t2\t3\t4\t5\t6";
  const std::string r2 = "2\t0.1\t1\t2\t3\t4\t5\t6";
  const std::string r3 = "3\t0.2\t1\t2\t3\t4\t5\t6";
  SUBCASE("fewer rows than NumFrames: truncated") {
    const std::string e = parseError(trcText(kTwo, 5, {r1, r2}));
    CHECK(contains(e, "bad.trc"));
    CHECK(contains(e, "truncated"));
    CHECK(contains(e, "5 frames"));
    CHECK(contains(e, "the header says 5 frames, the file holds 2"));
  }
  SUBCASE("more rows than NumFrames: all rows kept") {
    const auto d = parseTrc(trcText(kTwo, 1, {r1, r2, r3}), "x.trc");
    CHECK(d.frameCount() == 3);
  }
  SUBCASE("header only, NumFrames 0") {
    const auto d = parseTrc(trcText(kTwo, 0, {}), "x.trc");
    CHECK(d.frameCount() == 0);
    CHECK(d.markerCount() == 2);
  }
  SUBCASE("trailing blank lines are ignored") {
    const auto d = parseTrc(trcText(kTwo, 2, {r1, r2, "", "  ", ""}), "x.trc");
    CHECK(d.frameCount() == 2);
  }
}

TEST_CASE("bad rows name the source, the line and what is wrong") {
  const std::string ok = "1\t0\t1\t2\t3\t4\t5\t6";
  auto second = [&](const std::string& row) { return parseError(trcText(kTwo, 2, {ok, row})); };

  SUBCASE("too few fields") {
    const std::string e = second("2\t0.1\t1\t2\t3\t4");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "6 fields, expected 8"));
    CHECK(contains(e, "2 markers"));
  }
  SUBCASE("too many fields") {
    const std::string e = second("2\t0.1\t1\t2\t3\t4\t5\t6\t7\t8");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "10 fields"));
  }
  SUBCASE("non-numeric cell: line, column and label") {
    const std::string e = second("2\t0.1\t1\t2\t3\t4\tabc\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "column 7"));
    CHECK(contains(e, "a_2"));
    CHECK(contains(e, "abc"));
  }
  SUBCASE("number with trailing junk") {
    const std::string e = second("2\t0.1\t1.5x\t2\t3\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "column 3"));
    CHECK(contains(e, "a_1"));
  }
  SUBCASE("non-numeric time") {
    const std::string e = second("2\tsoon\t1\t2\t3\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "column 2"));
  }
  SUBCASE("non-numeric frame") {
    const std::string e = second("two\t0.1\t1\t2\t3\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "column 1"));
  }
  SUBCASE("out of range") {
    const std::string e = second("2\t0.1\t1\t2\t1000001\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "out of range"));
    CHECK(contains(e, "a_1"));
  }
  SUBCASE("out of range after unit conversion") {
    const std::string e = parseError(trcText(kTwo, 1, {"1\t0\t1\t2\t1001\t4\t5\t6"}, "m"));
    CHECK(contains(e, rowLine(0)));
    CHECK(contains(e, "out of range"));
  }
  SUBCASE("infinite") {
    const std::string e = second("2\t0.1\t1\t2\tinf\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "out of range"));
  }
  SUBCASE("only some of X/Y/Z") {
    const std::string e = second("2\t0.1\t1\t2\t3\t4\t\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "a_2"));
    CHECK(contains(e, "only some of X/Y/Z"));
  }
  SUBCASE("NaN mixed with numbers") {
    const std::string e = second("2\t0.1\tNaN\t2\t3\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "a_1"));
  }
  SUBCASE("time not increasing") {
    const std::string e = second("2\t0\t1\t2\t3\t4\t5\t6");
    CHECK(contains(e, rowLine(1)));
    CHECK(contains(e, "not after"));
  }
  SUBCASE("time going backwards") {
    const std::string e =
        parseError(trcText(kTwo, 3, {ok, "2\t0.2\t1\t2\t3\t4\t5\t6", "3\t0.1\t1\t2\t3\t4\t5\t6"}));
    CHECK(contains(e, rowLine(2)));
  }
}

TEST_CASE("bad headers are errors naming the source") {
  const std::string good = trcText(kTwo, 1, {"1\t0\t1\t2\t3\t4\t5\t6"});
  SUBCASE("empty input") {
    const std::string e = parseError("");
    CHECK(contains(e, "bad.trc"));
    CHECK(contains(e, "not a TRC file"));
  }
  SUBCASE("first line is not PathFileType") {
    const std::string e = parseError("frame,time,x\n1,0,1\n");
    CHECK(contains(e, "bad.trc:1:"));
    CHECK(contains(e, "not a TRC file"));
  }
  SUBCASE("ends inside the header, at every header line") {
    std::size_t pos = 0;
    for (int line = 1; line <= 4; ++line) {
      pos = good.find('\n', pos) + 1;
      const std::string e = parseError(good.substr(0, pos));
      CHECK(contains(e, "bad.trc:" + std::to_string(line + 1) + ":"));
      CHECK(contains(e, "not a TRC file"));
    }
    CHECK(contains(parseError("PathFileType\t4"), "not a TRC file"));
  }
  SUBCASE("NumMarkers disagrees with the labels") {
    const std::string e =
        parseError(trcText(kTwo, 1, {"1\t0\t1\t2\t3\t4\t5\t6"}, "mm", /*num_markers=*/3));
    CHECK(contains(e, "bad.trc:4:"));
    CHECK(contains(e, "NumMarkers 3"));
  }
  SUBCASE("duplicate labels") {
    const std::string e = parseError(trcText({"a_1", "a_1"}, 1, {"1\t0\t1\t2\t3\t4\t5\t6"}));
    CHECK(contains(e, "bad.trc:4:"));
    CHECK(contains(e, "a_1"));
    CHECK(contains(e, "twice"));
  }
  SUBCASE("missing header key") {
    std::string text = good;
    text.replace(text.find("NumMarkers"), 10, "NumThings");
    const std::string e = parseError(text);
    CHECK(contains(e, "bad.trc:2:"));
    CHECK(contains(e, "NumMarkers"));
  }
  SUBCASE("non-numeric NumFrames") {
    std::string text = good;
    text.replace(text.find("60\t60\t1"), 7, "60\t60\tx");
    const std::string e = parseError(text);
    CHECK(contains(e, "bad.trc:3:"));
    CHECK(contains(e, "NumFrames"));
  }
  SUBCASE("label line without Frame#") {
    std::string text = good;
    text.replace(text.find("Frame#"), 6, "Frame");
    CHECK(contains(parseError(text), "bad.trc:4:"));
  }
}

TEST_CASE("formatTrc / parseTrc round trip") {
  TrcData d;
  d.data_rate_hz = 120.0;
  d.camera_rate_hz = 240.0;
  d.labels = {"distal_1", "distal_2", "proximal_1"};
  const std::size_t frames = 50;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t f = 0; f < frames; ++f) {
    d.frame_numbers.push_back(static_cast<long>(f + 10));
    d.times_s.push_back(static_cast<double>(f) / 120.0);
    for (std::size_t m = 0; m < 3; ++m) {
      for (std::size_t a = 0; a < 3; ++a) {
        const bool missing = (f % 7 == 3 && m == 1);
        d.coords_mm.push_back(missing ? nan
                                      : std::sin(0.1 * static_cast<double>(f) + m) * 987.654321 +
                                            static_cast<double>(a) * 1e-7 - 0.000123456);
      }
    }
  }
  const std::string text = romscope::formatTrc(d, "round.trc");
  CHECK(text.rfind("PathFileType\t4\t(X/Y/Z)\tround.trc\n", 0) == 0);
  const TrcData back = parseTrc(text, "round.trc");
  CHECK(back.data_rate_hz == 120.0);
  CHECK(back.camera_rate_hz == 240.0);
  CHECK(back.units == "mm");
  CHECK(back.labels == d.labels);
  CHECK(back.frame_numbers == d.frame_numbers);
  REQUIRE(back.times_s.size() == frames);
  REQUIRE(back.coords_mm.size() == d.coords_mm.size());
  for (std::size_t f = 0; f < frames; ++f) CHECK(back.times_s[f] == d.times_s[f]);
  for (std::size_t i = 0; i < d.coords_mm.size(); ++i) {
    if (std::isnan(d.coords_mm[i])) {
      CHECK(std::isnan(back.coords_mm[i]));
    } else {
      CHECK(std::fabs(back.coords_mm[i] - d.coords_mm[i]) <= 1e-6);
    }
  }
  // formatting the parsed data again gives the same text
  CHECK(romscope::formatTrc(back, "round.trc") == text);
}

TEST_CASE("readTrc / writeTrc with files") {
  SUBCASE("fixture in metres") {
    const TrcData d = romscope::readTrc(ROMSCOPE_TEST_DATA_DIR "/io/small.trc");
    CHECK(d.units == "m");
    CHECK(d.data_rate_hz == 100.0);
    REQUIRE(d.labels == std::vector<std::string>{"distal_1", "distal_2"});
    REQUIRE(d.frameCount() == 3);
    CHECK(d.marker(0, 0)[0] == doctest::Approx(100.0));
    CHECK(d.marker(2, 1)[2] == doctest::Approx(3002.0));
    CHECK_FALSE(d.present(1, 0));
    CHECK(d.present(1, 1));
  }
  SUBCASE("missing file") {
    const std::string e = errorOf([] { romscope::readTrc("/nonexistent/dir/walk.trc"); });
    CHECK(contains(e, "/nonexistent/dir/walk.trc"));
    CHECK(contains(e, "cannot be opened"));
  }
  SUBCASE("directory") {
    const std::string e = errorOf([] { romscope::readTrc(ROMSCOPE_TEST_DATA_DIR); });
    CHECK(contains(e, "directory"));
  }
  SUBCASE("write then read") {
    const TrcData d = romscope::readTrc(ROMSCOPE_TEST_DATA_DIR "/io/small.trc");
    const auto path = std::filesystem::temp_directory_path() / "romscope_trc_test_out.trc";
    romscope::writeTrc(path, d);
    const TrcData back = romscope::readTrc(path);
    std::filesystem::remove(path);
    CHECK(back.units == "mm");
    CHECK(back.labels == d.labels);
    REQUIRE(back.coords_mm.size() == d.coords_mm.size());
    for (std::size_t i = 0; i < d.coords_mm.size(); ++i) {
      if (std::isnan(d.coords_mm[i])) {
        CHECK(std::isnan(back.coords_mm[i]));
      } else {
        CHECK(back.coords_mm[i] == doctest::Approx(d.coords_mm[i]).epsilon(1e-12));
      }
    }
  }
  SUBCASE("errors in a file name the path") {
    const auto path = std::filesystem::temp_directory_path() / "romscope_trc_test_bad.trc";
    {
      std::ofstream out(path, std::ios::binary);
      out << trcText(kTwo, 1, {"1\t0\t1\t2\t3"});
    }
    const std::string e = errorOf([&] { romscope::readTrc(path); });
    std::filesystem::remove(path);
    CHECK(contains(e, path.string() + ":7:"));
  }
}

TEST_CASE("random corruption of a valid file gives InputError or a parse, never a crash") {
  TrcData t;
  t.labels = {"a_1", "a_2", "a_3"};
  for (int f = 0; f < 40; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 60.0);
    for (int k = 0; k < 9; ++k) t.coords_mm.push_back(100.0 * k + f);
  }
  const std::string good = romscope::formatTrc(t, "fuzz.trc");
  std::mt19937 rng(99);
  const std::string alphabet = "0123456789.-+eE\t\n\r ,xNan";
  int parsed = 0, rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string s = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0:
          s[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          s.erase(at, 1 + rng() % 8);
          break;
        case 2:
          s.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          s.resize(at);
          break;  // truncation
      }
      if (s.empty()) break;
    }
    const std::string err = errorOf([&] { parseTrc(s, "fuzz.trc"); });
    if (err == "<no exception>") {
      ++parsed;
    } else {
      ++rejected;
      CHECK(err.rfind("fuzz.trc", 0) == 0);  // an InputError that names the source
    }
  }
  CHECK(rejected > 1000);
  CHECK(parsed > 0);
}
