// C3D files written by romscope's writer and read back: every label and point in order, gaps as
// residual −1, more than 255 labels and 65535 frames, TRC → C3D → TRC within 0.001 mm, the
// dispatch by extension, and damaged files that must fail cleanly.
#include "core/io/c3d.h"

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/marker_file.h"
#include "input_error_capture.h"

using romscope::formatC3d;
using romscope::parseC3d;
using romscope::TrcData;
using romscope::test::errorOf;

namespace {

// markers × frames of smooth motion; marker m misses every 7th frame from frame m on.
TrcData motion(std::size_t markers, std::size_t frames, double rate = 120) {
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = rate;
  for (std::size_t m = 0; m < markers; ++m) t.labels.push_back("M" + std::to_string(m) + ".x y");
  for (std::size_t f = 0; f < frames; ++f) {
    t.frame_numbers.push_back(static_cast<long>(f + 1));
    t.times_s.push_back(static_cast<double>(f) / rate);
    for (std::size_t m = 0; m < markers; ++m) {
      const bool gap = f >= m && (f - m) % 7 == 0;
      const double a = 0.01 * static_cast<double>(f) + static_cast<double>(m);
      for (int k = 0; k < 3; ++k) {
        t.coords_mm.push_back(gap ? std::nan("") : 1500.0 * std::sin(a + k) - 123.456789 * k);
      }
    }
  }
  return t;
}

void checkSame(const TrcData& a, const TrcData& b, double tolerance_mm) {
  REQUIRE(a.labels == b.labels);
  REQUIRE(a.frameCount() == b.frameCount());
  for (std::size_t f = 0; f < a.frameCount(); ++f) {
    for (std::size_t m = 0; m < a.markerCount(); ++m) {
      REQUIRE(a.present(f, m) == b.present(f, m));
      if (!a.present(f, m)) continue;
      for (int k = 0; k < 3; ++k)
        REQUIRE(std::fabs(a.marker(f, m)[k] - b.marker(f, m)[k]) <= tolerance_mm);
    }
  }
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("written and read back: labels, rate, frames, coordinates, gaps") {
  const TrcData t = motion(5, 300);
  const std::string bytes = formatC3d(t, "w.c3d");
  CHECK(bytes.size() % 512 == 0);
  CHECK(static_cast<unsigned char>(bytes[1]) == 0x50);
  CHECK(static_cast<unsigned char>(bytes[512 + 3]) == 84);  // Intel
  CHECK(contains(bytes, "SOFTWARE"));
  CHECK(contains(bytes, "romscope"));
  const TrcData d = parseC3d(bytes, "w.c3d");
  checkSame(t, d, 1e-3);
  CHECK(d.data_rate_hz == 120.0);
  CHECK(d.frame_numbers == t.frame_numbers);
  CHECK(d.times_s.back() == doctest::Approx(t.times_s.back()));
  CHECK(d.units == "mm");
}

TEST_CASE("the writer's first frame number comes back") {
  TrcData t = motion(2, 10);
  for (auto& f : t.frame_numbers) f += 99999;
  const TrcData d = parseC3d(formatC3d(t, "f.c3d"), "f.c3d");
  CHECK(d.frame_numbers.front() == 100000);
  CHECK(d.frame_numbers.back() == 100009);
}

TEST_CASE("300 labels: POINT:LABELS and LABELS2") {
  const TrcData t = motion(300, 3);
  const std::string bytes = formatC3d(t, "many.c3d");
  CHECK(contains(bytes, "LABELS2"));
  checkSame(t, parseC3d(bytes, "many.c3d"), 1e-3);
}

TEST_CASE("255 labels of 200 characters: no parameter record is longer than its 16-bit offset") {
  TrcData t = motion(255, 2);
  for (std::size_t m = 0; m < t.labels.size(); ++m) {
    t.labels[m] = std::string(197, 'a') + std::to_string(100 + m);
  }
  checkSame(t, parseC3d(formatC3d(t, "long_labels.c3d"), "long_labels.c3d"), 1e-3);
}

TEST_CASE("70000 frames: POINT:LONG_FRAMES and the TRIAL fields") {
  const TrcData t = motion(1, 70000, 1000);
  const std::string bytes = formatC3d(t, "long.c3d");
  CHECK(contains(bytes, "LONG_FRAMES"));
  CHECK(contains(bytes, "ACTUAL_END_FIELD"));
  const TrcData d = parseC3d(bytes, "long.c3d");
  checkSame(t, d, 1e-3);
  CHECK(d.frame_numbers.back() == 70000);
}

TEST_CASE("no frames, no markers") {
  TrcData t;
  CHECK(parseC3d(formatC3d(t, "e.c3d"), "e.c3d").frameCount() == 0);
  t = motion(3, 0);
  CHECK(parseC3d(formatC3d(t, "e.c3d"), "e.c3d").labels == t.labels);
}

TEST_CASE("TRC -> C3D -> TRC: equal within 0.001 mm, gaps stay gaps") {
  const TrcData trc = romscope::parseTrc(romscope::formatTrc(motion(4, 500), "a.trc"), "a.trc");
  const TrcData c3d = parseC3d(formatC3d(trc, "b.c3d"), "b.c3d");
  const TrcData back = romscope::parseTrc(romscope::formatTrc(c3d, "c.trc"), "c.trc");
  checkSame(trc, back, 1e-3);
  CHECK(back.times_s == c3d.times_s);
}

TEST_CASE("files by extension, case-insensitive; other extensions are refused by name") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "romscope_c3d_test";
  fs::create_directories(dir);
  const TrcData t = motion(3, 20);
  for (const char* name : {"x.c3d", "X.C3D", "x.trc", "x.TRC"}) {
    CAPTURE(name);
    romscope::writeMarkerFile(dir / name, t);
    checkSame(t, romscope::readMarkerFile(dir / name), 1e-3);
  }
  CHECK(romscope::markerFileKind(dir / "X.C3D") == romscope::MarkerFileKind::C3d);
  const std::string e = errorOf([&] { romscope::readMarkerFile(dir / "walk.csv"); });
  CHECK(contains(e, "walk.csv"));
  CHECK(contains(e, ".csv"));
  CHECK(contains(errorOf([&] { romscope::readC3d(dir / "none.c3d"); }),
                 "none.c3d: cannot be opened"));
  CHECK(contains(errorOf([&] { romscope::readC3d(dir); }), "directory"));
  fs::remove_all(dir);
}

TEST_CASE("the writer refuses what C3D cannot hold") {
  TrcData t = motion(1, 2);
  t.labels[0] = std::string(300, 'a');
  CHECK(contains(errorOf([&] { formatC3d(t, "w.c3d"); }), "longer than C3D's 255"));
  t = motion(1, 2);
  t.data_rate_hz = 0;
  CHECK(contains(errorOf([&] { formatC3d(t, "w.c3d"); }), "frame rate"));
}

TEST_CASE("damaged files: every cut and random byte errors give an InputError or data, no crash") {
  const std::string good = formatC3d(motion(3, 40), "fuzz.c3d");
  for (std::size_t n = 0; n < good.size(); n += 37) {
    const std::string e = errorOf([&] { parseC3d(good.substr(0, n), "fuzz.c3d"); });
    CHECK((e == "<no exception>" || e.rfind("fuzz.c3d: ", 0) == 0));
  }
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    std::string s = good;
    for (int k = 0; k < 4; ++k) {
      const std::size_t at = rng() % std::min<std::size_t>(s.size(), 2048);
      s[at] = static_cast<char>(rng());
    }
    const std::string e = errorOf([&] { parseC3d(s, "fuzz.c3d"); });
    CHECK((e == "<no exception>" || e.rfind("fuzz.c3d: ", 0) == 0));
  }
}
