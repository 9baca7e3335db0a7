// Tests the romscope command line as a user runs it (app/): the analyze contract, exit codes,
// and one clear message for every kind of bad input.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/io/trc.h"
#include "core/tracking/carrier.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using namespace romscope;

namespace {

using test::Result;
using test::slurp;
using test::spit;

fs::path tempDir() {
  return test::scratchDir();
}

Result run(const std::string& args) {
  return test::runRomscope(args);
}

const CarrierDefinition kDistal{"forearm", {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}}};

// A TRC of one 4-marker carrier "forearm": still for 60 frames (1 s), then flexing about its Z
// axis by 1° per frame; frame 45 misses two markers.
TrcData makeTrc(int frames = 150) {
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = 60;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("forearm_" + std::to_string(i));
  const Eigen::Matrix3d F = *carrierFrame(kDistal.markers_mm);
  const Eigen::Matrix3d mount =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  for (int f = 0; f < frames; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 60.0);
    const double deg = f < 60 ? 0.0 : f - 59.0;
    const Eigen::Matrix3d C = mount * axisRotation(2, deg * kRadPerDeg);
    for (std::size_t m = 0; m < 4; ++m) {
      Eigen::Vector3d p = C * F.transpose() * (kDistal.markers_mm[m] - kDistal.markers_mm[0]) +
                          Eigen::Vector3d(100, 50, -1500);
      if (f == 44 && m < 2) p.setConstant(std::nan(""));
      for (int k = 0; k < 3; ++k) t.coords_mm.push_back(p[k]);
    }
  }
  return t;
}

fs::path writeGood(const std::string& name = "good.trc") {
  const fs::path p = tempDir() / name;
  writeTrc(p, makeTrc());
  return p;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("analyze: one row per frame with the contract's columns and correct angles") {
  const fs::path trc = writeGood();
  const Result r = run("analyze " + trc.string() +
                       " --distal forearm --sequence ZYX --neutral-frames 30 --output -");
  REQUIRE(r.code == 0);
  const auto rows = csvRows(r.out);
  REQUIRE(rows.size() == 151);
  CHECK(rows[0][0] == "frame");
  CHECK(rows[0][5] == "valid");
  for (std::size_t f = 1; f <= 150; ++f) {
    const double expected = f <= 60 ? 0.0 : f - 60.0;
    if (f == 45) {
      CHECK(rows[f][5] == "0");
      CHECK(rows[f][2].empty());
      continue;
    }
    REQUIRE(rows[f][5] == "1");
    CHECK(std::stod(rows[f][2]) == doctest::Approx(expected).epsilon(1e-6));
    CHECK(std::abs(std::stod(rows[f][3])) < 1e-3);
  }
  CHECK(r.err.find("150 frames, 149 valid") != std::string::npos);
  CHECK(r.err.find("max    90.00°") != std::string::npos);
}

TEST_CASE("analyze with --joint adds the clinical columns and writes the output file") {
  const fs::path trc = writeGood();
  const fs::path out = tempDir() / "elbow.csv";
  const Result r = run("analyze " + trc.string() +
                       " --distal forearm --joint elbow --side left --output " + out.string());
  REQUIRE(r.code == 0);
  const auto rows = csvRows(slurp(out));
  CHECK(rows[0][6] == "flexion_extension_deg");
  CHECK(std::stod(rows[150][6]) == doctest::Approx(90).epsilon(1e-6));
  CHECK(r.err.find("left elbow") != std::string::npos);
  CHECK(r.err.find("flexion/extension") != std::string::npos);
}

TEST_CASE("analyze with --carriers uses the JSON definition") {
  const fs::path trc = writeGood();
  const fs::path json = tempDir() / "carriers.json";
  spit(
      json,
      R"({"carriers": [{"name": "forearm", "markers_mm": [[0,0,0],[80,0,0],[20,60,0],[50,20,35]]}]})");
  const Result r = run("analyze " + trc.string() + " --distal forearm --sequence ZXY --carriers " +
                       json.string() + " --output -");
  REQUIRE(r.code == 0);
  const auto rows = csvRows(r.out);
  CHECK(std::stod(rows[150][2]) == doctest::Approx(90).epsilon(1e-6));
  CHECK(std::stod(rows[150][rows[0].size() - 2]) < 1e-6);  // residual of an exact fit
}

TEST_CASE("bad input: one clear message naming the file (and line), non-zero exit, no crash") {
  const std::string good = slurp(writeGood());
  struct Case {
    const char* name;
    std::string content;
    std::string extra_args;
    int code;
    std::string expect;
  };
  std::string wrong_width = good, bad_cell = good, bad_units = good;
  wrong_width.erase(wrong_width.rfind('\t'));  // the last row loses its last cell
  wrong_width.push_back('\n');
  bad_cell.insert(bad_cell.find("\n1\t") + 3, 1, 'x');  // "x0" as the first row's time
  const std::size_t units = bad_units.find("\tmm\t");
  bad_units = bad_units.substr(0, units) + "\tinch\t" + bad_units.substr(units + 4);
  const std::vector<Case> cases = {
      {"empty.trc", "", "", 1, "empty.trc"},
      {"truncated.trc", good.substr(0, good.size() / 2), "", 1, "truncated.trc"},
      {"not.trc", "hello world\n1,2,3\n", "", 1, "not.trc"},
      {"width.trc", wrong_width, "", 1, "width.trc:"},
      {"cell.trc", bad_cell, "", 1, "cell.trc:7"},
      {"units.trc", bad_units, "", 1, "inch"},
      {"labels.trc", good, " --proximal thigh", 1, "thigh_1"},
      {"neutral.trc", good, " --neutral-frames 500", 1, "longer than the data"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const fs::path p = tempDir() / c.name;
    spit(p, c.content);
    const Result r =
        run("analyze " + p.string() + " --distal forearm --sequence ZYX --output -" + c.extra_args);
    CHECK(r.code == c.code);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(r.err.find(c.name) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one message
  }
}

TEST_CASE("bad input: carriers with too few markers, malformed JSON, missing file") {
  const fs::path trc = writeGood();
  TrcData two = makeTrc();
  two.labels = {"forearm_1", "forearm_2", "x_1", "x_2"};
  const fs::path two_path = tempDir() / "two.trc";
  writeTrc(two_path, two);
  Result r = run("analyze " + two_path.string() + " --distal forearm --sequence ZYX --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("at least 3") != std::string::npos);

  const fs::path bad_json = tempDir() / "bad.json";
  spit(bad_json, "{\"carriers\": [ {\"name\": \"forearm\", \"markers_mm\": [[0,0,0],[1,2]] ]}");
  r = run("analyze " + trc.string() + " --distal forearm --sequence ZYX --carriers " +
          bad_json.string() + " --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("bad.json") != std::string::npos);

  const fs::path mismatch = tempDir() / "three.json";
  spit(mismatch,
       R"({"carriers": [{"name": "forearm", "markers_mm": [[0,0,0],[80,0,0],[20,60,0]]}]})");
  r = run("analyze " + trc.string() + " --distal forearm --sequence ZYX --carriers " +
          mismatch.string() + " --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("3 markers") != std::string::npos);

  r = run("analyze " + (tempDir() / "missing.trc").string() +
          " --distal forearm --sequence ZYX --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("missing.trc") != std::string::npos);

  r = run("analyze " + trc.string() +
          " --distal forearm --sequence ZYX --output /nonexistent/dir/out.csv");
  CHECK(r.code == 1);
  CHECK(r.err.find("/nonexistent/dir/out.csv") != std::string::npos);
}

TEST_CASE("usage errors exit 2") {
  const std::string trc = writeGood().string();
  for (const std::string& args : std::vector<std::string>{
           "analyze " + trc + " --distal forearm --sequence ZZY --output -",
           "analyze " + trc + " --distal forearm --sequence ABC --output -",
           "analyze " + trc + " --distal forearm --output -",
           "analyze " + trc + " --distal forearm --joint elbow --output -",
           "analyze " + trc + " --distal forearm --joint finger --side left --output -",
           "analyze " + trc +
               " --distal forearm --sequence ZYX --joint elbow --side left --output -",
           "analyze " + trc + " --distal forearm --sequence ZYX --neutral-frames 0 --output -",
           "analyze " + trc + " --distal forearm --sequence ZYX", "frobnicate",
           "accuracy --trials 0"}) {
    INFO(args);
    const Result r = run(args);
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
  }
  CHECK(run("--help").code == 0);
}

TEST_CASE("accuracy --json follows the contract and meets the targets") {
  const Result r = run("accuracy --json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["groups"].size() == 3);
  const char* names[3] = {"A", "B", "C"};
  for (int k = 0; k < 3; ++k) {
    const auto& g = j["groups"][k];
    CHECK(g["name"] == names[k]);
    CHECK(g["trials"] == 10);
    CHECK(g["max_deg"].get<double>() <= 0.10);
    CHECK(g["mean_deg"].get<double>() >= 0);
    CHECK(g["variance_deg2"].get<double>() >= 0);
    CHECK(g["gauss_newton"]["max_deg"].get<double>() <= 0.10);
  }
  CHECK(j["noise_model"].get<std::string>().find("0.250 mm") != std::string::npos);
  const Result table = run("accuracy");
  CHECK(table.code == 0);
  CHECK(table.out.find("noise model") != std::string::npos);
  CHECK(table.out.find("Gauss-Newton") != std::string::npos);
}

TEST_CASE("demo runs the simulated exam to the ROM summary") {
  const Result r = run("demo --speed 0");
  REQUIRE(r.code == 0);
  CHECK(r.out.find("ROM summary, right elbow") != std::string::npos);
  CHECK(r.out.find("flexion/extension") != std::string::npos);
  CHECK(r.out.find("% of normal flexion") != std::string::npos);
}

TEST_CASE("with no display, romscope says so in one line and runs the terminal live view") {
  const auto err = test::scratchDir() / "nodisplay_err.txt";
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY timeout --preserve-status -s INT 6 " +
                          std::string(ROMSCOPE_EXE) + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  const std::string text = test::slurp(err);
  INFO(text);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);  // Ctrl-C ends the live view cleanly
  const auto first_line = text.substr(0, text.find('\n'));
  CHECK(first_line.find("no display") != std::string::npos);
  CHECK(first_line.find("romscope measure") != std::string::npos);
  CHECK(text.find("tracking") != std::string::npos);  // the emulator answered; angles followed
  CHECK(text.find("neutral pose from") != std::string::npos);
}
