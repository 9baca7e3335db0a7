// Tests `romscope analyze` end to end on a gait-like trial with no still start: two clusters of
// skin markers named by labels alone (thigh_1…4, shank_1…4) that deform by up to 2 mm per axis,
// with one marker moved 20 mm in a few frames. The summary says how many frames are valid,
// which gate each cluster got and why, and how to give a neutral.
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "core/io/trc.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using namespace romscope;

namespace {

const Eigen::Vector3d kThigh[4] = {{0, 0, 0}, {90, 0, 0}, {25, 70, 0}, {55, 25, 40}};
const Eigen::Vector3d kShank[4] = {{0, 0, 0}, {75, 0, 0}, {-20, 65, 0}, {35, 45, 30}};
constexpr int kFrames = 600;
constexpr int kMovedFrames[] = {100, 333, 470};  // shank_2 moved 20 mm

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * kRadPerDeg, axis.normalized()).matrix();
}

bool moved(int f) {
  for (int m : kMovedFrames)
    if (m == f) return true;
  return false;
}

// Walking at 1.2 m/s, the thigh swinging ±25° and the knee flexing 0–60° at 1 Hz from frame 1.
TrcData walkingTrial() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> skin(-2.0, 2.0);
  std::normal_distribution<double> tracker(0.0, 0.25 / std::sqrt(3.0));
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = 100;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("thigh_" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) t.labels.push_back("shank_" + std::to_string(i));
  const Eigen::Matrix3d mount = about({1, -2, 0.5}, 40);
  for (int f = 0; f < kFrames; ++f) {
    const double s = f / 100.0, phase = 2 * M_PI * s;
    const Eigen::Matrix3d thigh = about({0, 1, 0.2}, 25 * std::sin(phase)) * mount;
    const Eigen::Matrix3d shank = thigh * about({0, 0, 1}, 30 + 30 * std::sin(phase + 1));
    const Eigen::Vector3d hip(1200 * s - 400, 100, -1600);
    const Eigen::Vector3d knee = hip + thigh * Eigen::Vector3d(0, -400, 0);
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(s);
    for (int m = 0; m < 8; ++m) {
      Eigen::Vector3d p = m < 4 ? Eigen::Vector3d(thigh * kThigh[m] + hip)
                                : Eigen::Vector3d(shank * kShank[m - 4] + knee);
      p += Eigen::Vector3d(skin(rng), skin(rng), skin(rng));
      p += Eigen::Vector3d(tracker(rng), tracker(rng), tracker(rng));
      if (m == 5 && moved(f)) p += 20.0 * Eigen::Vector3d(1, 2, -1).normalized();
      for (int k = 0; k < 3; ++k) t.coords_mm.push_back(p[k]);
    }
  }
  return t;
}

long validFrames(const std::string& err) {
  const auto at = err.find(" frames, ");
  REQUIRE(at != std::string::npos);
  return std::stol(err.substr(at + 9));
}

}  // namespace

TEST_CASE("analyze a walk with no still start and skin-marker clusters named by labels") {
  const fs::path trc = test::scratchDir() / "walk.trc";
  writeTrc(trc, walkingTrial());
  const fs::path csv = test::scratchDir() / "walk.csv";
  const test::Result r = test::runRomscope("analyze " + trc.string() +
                                           " --distal shank --proximal thigh --joint knee "
                                           "--side right --output " +
                                           csv.string());
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find(std::to_string(kFrames) + " frames, ") != std::string::npos);
  // ≥ 95 % of the frames without a moved marker, and none of those
  const long valid = validFrames(r.err);
  CHECK(valid >= 0.95 * (kFrames - 3));
  CHECK(valid <= kFrames - 3);
  std::istringstream rows(test::slurp(csv));
  std::string line;
  std::getline(rows, line);
  for (int f = 0; std::getline(rows, line); ++f)
    if (moved(f)) {
      CAPTURE(line);
      CHECK(line.find(",0,") != std::string::npos);  // valid = 0
    }
  // the gate line per cluster and why
  CHECK(r.err.find("shank: residual gate ") != std::string::npos);
  CHECK(r.err.find("thigh: residual gate ") != std::string::npos);
  CHECK(r.err.find("from this cluster's own spread (skin markers, labels only") !=
        std::string::npos);
  // the neutral window moved: how to give one
  CHECK(r.err.find("the segment moved during the neutral window") != std::string::npos);
  CHECK(r.err.find("--neutral-from STATIC.trc") != std::string::npos);
  CHECK(r.err.find("--calibration CAL.json") != std::string::npos);
}

TEST_CASE("analyze with a still start and rigid carriers keeps the 2 mm gate and gives no hint") {
  TrcData t = walkingTrial();
  // hold the first second still: copy frame 1's markers over frames 2–100
  for (int f = 1; f < 100; ++f)
    for (int c = 0; c < 24; ++c) t.coords_mm[f * 24 + c] = t.coords_mm[c];
  const fs::path trc = test::scratchDir() / "still_start.trc";
  writeTrc(trc, t);
  const fs::path carriers = test::scratchDir() / "rigid.json";
  std::ostringstream json;
  json << R"({"carriers": [{"name": "shank", "markers_mm": [)";
  for (int m = 0; m < 4; ++m)
    json << (m ? "," : "") << "[" << kShank[m].x() << "," << kShank[m].y() << "," << kShank[m].z()
         << "]";
  json << R"(]}, {"name": "thigh"}]})";
  test::spit(carriers, json.str());
  const test::Result r = test::runRomscope("analyze " + trc.string() +
                                           " --distal shank --proximal thigh --joint knee "
                                           "--side right --carriers " +
                                           carriers.string() + " --output -");
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("shank: residual gate 2.0 mm, distance 4.0 mm: rigid carrier") !=
        std::string::npos);
  CHECK(r.err.find("thigh: residual gate ") != std::string::npos);
  CHECK(r.err.find("--neutral-from STATIC.trc") == std::string::npos);
}
