// The visualiser's command line (issue 19.7–8): --version, --replay FILE.rsrec (a bad file is a
// clear error; without a display the terminal live view replays it through the same live
// session), and measure --calibration refusing a calibration made for other carriers.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <doctest/doctest.h>

#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::runRomscope;
using romscope::test::scratchDir;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

// no display: the visualiser falls back to the terminal live view
const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

std::string projectVersion() {
  const std::string cmake = slurp(fs::path(ROMSCOPE_ASSETS_DIR) / ".." / "CMakeLists.txt");
  std::smatch m;
  REQUIRE(std::regex_search(cmake, m, std::regex(R"(project\(romscope VERSION ([0-9.]+))")));
  return m[1];
}

// Some seconds of the built-in emulator, recorded.
fs::path recordSim(const std::string& name, int seconds) {
  const fs::path rec = scratchDir() / name;
  fs::remove(rec);
  const Result r = runRomscope(
      "record --device sim --seconds " + std::to_string(seconds) + " --output " + rec.string(),
      kNoDisplay);
  REQUIRE(r.code == 0);
  return rec;
}

}  // namespace

TEST_CASE("romscope --version prints the project's version and exits 0") {
  const Result r = runRomscope("--version");
  CHECK(r.code == 0);
  CHECK(r.out == "romscope " + projectVersion() + "\n");
}

TEST_CASE("romscope --replay: a file that is not a recording is a clear error (exit 1)") {
  Result r = runRomscope("--replay " + (scratchDir() / "missing.rsrec").string(), kNoDisplay);
  CHECK(r.code == 1);
  CHECK(r.err.find("missing.rsrec") != std::string::npos);
  const fs::path text = scratchDir() / "not_a_recording.rsrec";
  spit(text, "hello\n");
  r = runRomscope("--replay " + text.string(), kNoDisplay);
  CHECK(r.code == 1);
  CHECK(r.err.find("not_a_recording.rsrec") != std::string::npos);
  CHECK(r.err.rfind("romscope: ", 0) == 0);  // through the one guard
}

TEST_CASE("romscope --replay without a display: the terminal live view replays the recording") {
  const fs::path rec = recordSim("replay_me.rsrec", 1);
  const Result r = runRomscope("--replay " + rec.string(), kNoDisplay);
  CHECK(r.code == 0);
  CHECK(r.err.find("live view of `romscope measure` on " + rec.string()) != std::string::npos);
  CHECK(r.err.find("built-in emulator") == std::string::npos);
}

TEST_CASE("measure --calibration made for other carriers is refused by its residual gate") {
  const fs::path dir = scratchDir() / "calibration_misfit";
  fs::create_directories(dir);
  // carriers of another shape than the emulator's default ones (the recording wears those)
  const fs::path other = dir / "other_carriers.json";
  spit(other, R"({"carriers": [
    {"name": "proximal", "markers_mm": [[0,0,0],[0,40,60],[0,0,130],[0,-65,55]]},
    {"name": "distal", "markers_mm": [[0,0,0],[0,0,80],[0,35,150],[0,-40,200]]}]})");
  Result r =
      runRomscope("sim --seed 3 --carriers " + other.string() + " --write-static " + dir.string());
  REQUIRE(r.code == 0);
  const std::string cal = (dir / "cal.json").string();
  r = runRomscope("calibrate " + (dir / "static.trc").string() + " --markerset " +
                  (dir / "markerset.json").string() + " --output " + cal);
  REQUIRE(r.code == 0);
  // 8 s: more than the check's 60 frames in view even when a loaded machine slows the emulator
  const fs::path rec = recordSim("default_carriers.rsrec", 8);
  r = runRomscope("measure --device " + rec.string() + " --replay-speed 0 --calibration " + cal +
                  " --joint elbow --side right --output " + (dir / "angles.csv").string());
  CHECK(r.code == 1);  // a calibration error (docs/errors.md)
  CHECK(r.err.find("romscope measure: " + cal) != std::string::npos);
  CHECK(r.err.find("does not fit the carriers in view") != std::string::npos);
}
