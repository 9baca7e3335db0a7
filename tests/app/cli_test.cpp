// Tests the romscope command line as a user runs it (app/): the analyze contract, exit codes,
// and one clear message for every kind of bad input.
#include <algorithm>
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
  const auto col =
      std::find(rows[0].begin(), rows[0].end(), "residual_distal_mm") - rows[0].begin();
  CHECK(std::stod(rows[150][static_cast<std::size_t>(col)]) < 1e-6);  // residual of an exact fit
  CHECK(rows[0].back() == "invalid_reason");
  CHECK(rows[150].back().empty());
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

TEST_CASE("accuracy --json follows the contract: simulation, noise model, all groups and fields") {
  const Result r = run("accuracy --json --trials 3");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["source"] == "simulation");
  CHECK(j["setup"] == "recommended");
  CHECK(j["noise"]["model"] == "polaris");
  CHECK(j["noise"]["distortion_rms3d_mm"] == 0.25);
  CHECK(j["noise"]["jitter_tau_s"] == 0.1);
  CHECK(j["noise_model"].get<std::string>().find("correlation length 300 mm") != std::string::npos);
  CHECK(j["paper_max_deg"]["source"].get<std::string>().find("real device") != std::string::npos);
  CHECK(j["paper_max_deg"]["A"] == 0.29);
  for (const char* key : {"protocol", "rate_hz", "window_s", "seed", "carrier", "solver",
                          "max_misalignment_deg", "strap_offset_deg", "pointer_rms3d_mm"})
    CHECK_MESSAGE(j.contains(key), key);
  REQUIRE(j["groups"].size() == 6);
  const char* names[6] = {"A", "B", "C", "D", "D", "D"};
  const char* cals[6] = {"functional", "functional", "functional",
                         "none",       "landmarks",  "functional"};
  for (int k = 0; k < 6; ++k) {
    const auto& g = j["groups"][k];
    INFO("group " << k);
    CHECK(g["name"] == names[k]);
    CHECK(g["calibration"] == cals[k]);
    CHECK(g["trials"] == 3);
    for (const char* reading : {"single_frame", "window"})
      for (const char* part : {"driven", "crosstalk"})
        for (const char* stat : {"mean_deg", "variance_deg2", "max_deg"})
          CHECK(g[reading][part][stat].get<double>() >= 0);
    CHECK(g["predicted_frame_sd_deg"].get<double>() > 0);
    REQUIRE(g["readings"].size() == 3);
    const auto& t = g["readings"][0];
    CHECK(t["frame_error_deg"].size() == 3);
    CHECK(t["window_error_deg"].size() == 3);
    for (const char* key :
         {"target_deg", "axis_offset_deg", "expected_crosstalk_deg", "calibration_axis_error_deg"})
      CHECK_MESSAGE(t.contains(key), key);
  }
  const Result table = run("accuracy --trials 2");
  CHECK(table.code == 0);
  CHECK(table.out.find("SIMULATION") != std::string::npos);
  CHECK(table.out.find("real device") != std::string::npos);
  CHECK(table.out.find("noise model: polaris") != std::string::npos);
}

TEST_CASE("accuracy --noise-model white on an aligned protractor meets the old targets") {
  const Result r =
      run("accuracy --json --noise-model white --noise-mm 0.25 --max-misalignment-deg 0 "
          "--calibration none --setup paper");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["noise"]["model"] == "white");
  CHECK(j["solver"] == "gauss_newton");
  CHECK(j["carrier_markers"] == 3);
  for (int k = 0; k < 3; ++k) CHECK(j["groups"][k]["window"]["driven"]["max_deg"] <= 0.15);
  CHECK(run("accuracy --json --noise-model white --seed 5").out ==
        run("accuracy --json --noise-model white --seed 5").out);
}

TEST_CASE("accuracy usage errors exit 2") {
  for (const std::string args :
       {"accuracy --noise-mm 0.3", "accuracy --noise-model gaussian", "accuracy --setup lab",
        "accuracy --calibration cast", "accuracy --distortion-mm -1", "accuracy --jitter-mm 20",
        "accuracy --max-misalignment-deg 90", "accuracy --window-s 0",
        "accuracy --correlation-mm 1", "accuracy --noise-model white --noise-mm 11"}) {
    INFO(args);
    const Result r = run(args);
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
  }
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
