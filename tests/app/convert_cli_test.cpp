// romscope convert as a user runs it: TRC → C3D → TRC keeps every label, point and gap within
// 0.001 mm; a recording converts on export's path; analyze takes the C3D as it takes the TRC;
// bad names and files get a clear message and the right exit code.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/io/c3d.h"
#include "core/io/recording.h"
#include "core/io/trc.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::TrcData;
using romscope::test::Result;

namespace {

fs::path dir() {
  return romscope::test::scratchDir();
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

const std::string kCarriers = std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json";

// A carrier "forearm" of four markers turning about one axis; frame 30 misses marker 2.
TrcData forearm() {
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = 60;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("forearm_" + std::to_string(i));
  const double layout[4][3] = {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}};
  for (int f = 0; f < 150; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 60.0);
    const double a = f < 60 ? 0.0 : (f - 59) * M_PI / 180.0;
    for (int m = 0; m < 4; ++m) {
      const double x = layout[m][0], y = layout[m][1], z = layout[m][2];
      const bool gap = f == 30 && m == 1;
      const double p[3] = {100 + x * std::cos(a) - y * std::sin(a),
                           50 + x * std::sin(a) + y * std::cos(a), -1500 + z};
      for (double v : p) t.coords_mm.push_back(gap ? std::nan("") : v);
    }
  }
  return t;
}

void checkSame(const TrcData& a, const TrcData& b) {
  REQUIRE(a.labels == b.labels);
  REQUIRE(a.frameCount() == b.frameCount());
  for (std::size_t f = 0; f < a.frameCount(); ++f) {
    for (std::size_t m = 0; m < a.markerCount(); ++m) {
      REQUIRE(a.present(f, m) == b.present(f, m));
      if (!a.present(f, m)) continue;
      for (int k = 0; k < 3; ++k) REQUIRE(std::fabs(a.marker(f, m)[k] - b.marker(f, m)[k]) < 1e-3);
    }
  }
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("convert TRC -> C3D -> TRC keeps labels, points and gaps") {
  const fs::path trc = dir() / "conv.trc", c3d = dir() / "conv.c3d", back = dir() / "back.trc";
  romscope::writeTrc(trc, forearm());
  Result r = run("convert " + trc.string() + " " + c3d.string());
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "150 frames, 4 markers (1 gaps)"));
  checkSame(romscope::readTrc(trc), romscope::readC3d(c3d));
  r = run("convert " + c3d.string() + " " + back.string());
  REQUIRE(r.code == 0);
  checkSame(romscope::readTrc(trc), romscope::readTrc(back));
}

TEST_CASE("convert, then analyze reads the C3D as it reads the TRC") {
  const fs::path trc = dir() / "an.trc", c3d = dir() / "an.C3D";
  romscope::writeTrc(trc, forearm());
  REQUIRE(run("convert " + trc.string() + " " + c3d.string()).code == 0);
  const Result a = run("analyze " + trc.string() + " --distal forearm --sequence ZYX --output -");
  const Result b = run("analyze " + c3d.string() + " --distal forearm --sequence ZYX --output -");
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(a.out.size() > 1000);
  CHECK(std::count(a.out.begin(), a.out.end(), '\n') ==
        std::count(b.out.begin(), b.out.end(), '\n'));
}

TEST_CASE("a recording converts to C3D on export's path; export writes C3D too") {
  const fs::path rec = dir() / "conv.rsrec", c3d = dir() / "rec.c3d", ex = dir() / "ex.c3d";
  REQUIRE(run("record --device sim --seconds 1 --output " + rec.string()).code == 0);
  Result r = run("convert " + rec.string() + " " + c3d.string() + " --markerset " + kCarriers);
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "romscope convert:"));
  const TrcData d = romscope::readC3d(c3d);
  CHECK(d.findLabel("distal_4").has_value());
  // every recorded frame (how many 1 s holds is the machine's pace)
  const std::size_t recorded = romscope::readRecording(rec).frames.size();
  CHECK(recorded > 0);
  CHECK(d.frameCount() == recorded);
  r = run("export " + rec.string() + " --trc " + ex.string() + " --carriers " + kCarriers);
  REQUIRE(r.code == 0);
  CHECK(romscope::readC3d(ex).labels == d.labels);
}

TEST_CASE("convert: usage errors exit 2, bad files exit 1, each with a message naming it") {
  const fs::path trc = dir() / "u.trc";
  romscope::writeTrc(trc, forearm());
  Result r = run("convert " + trc.string() + " out.xyz");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "out.xyz"));
  r = run("convert notes.txt out.trc");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "notes.txt"));
  r = run("convert rec.rsrec out.c3d");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--markerset"));
  r = run("convert " + trc.string() + " out.c3d --markerset " + kCarriers);
  CHECK(r.code == 2);
  r = run("convert");
  CHECK(r.code == 2);

  r = run("convert " + (dir() / "missing.c3d").string() + " out.trc");
  CHECK(r.code == 1);
  CHECK(contains(r.err, "missing.c3d"));
  const fs::path junk = dir() / "junk.c3d";
  romscope::test::spit(junk, std::string(1000, 'x'));
  r = run("convert " + junk.string() + " " + (dir() / "j.trc").string());
  CHECK(r.code == 1);
  CHECK(contains(r.err, "junk.c3d: is not a valid C3D file"));
}
