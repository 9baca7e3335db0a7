// romscope calibrate SESSION.rsrec --pointer: the emulator's examiner's calibration session (the
// pivot, the pointer held on each landmark, the functional movement) recorded as a Polaris
// recording, calibrated by replaying it through the visualiser's LiveCalibration; then measure
// with that CAL.json reads the emulator's exam against its truth. And every refusal.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "core/calibration/calibration_file.h"
#include "core/calibration/pointer_file.h"
#include "core/geometry/rotation.h"
#include "core/io/recording.h"
#include "core/sim/exam_model.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

// The emulator's subject of `romscope sim --joint elbow --side right --seed 3` (misalign 25°).
romscope::ExamConfig sessionConfig() {
  romscope::ExamConfig cfg;
  cfg.joint = romscope::Joint::Elbow;
  cfg.side = romscope::Side::Right;
  cfg.calibration_session = true;
  cfg.misalign_deg = 25;
  cfg.misalign_seed = 3;
  cfg.landmark_seed = 3;
  cfg.seed = 3;
  return cfg;
}

// The simulator's frames with from_s ≤ time < until_s recorded as a Polaris records them (the
// strays only, unlabelled); truth: each recorded frame's true clinical angles.
std::string recordSession(const fs::path& path, double from_s, double until_s,
                          std::map<long, Eigen::Vector3d>* truth = nullptr) {
  romscope::ExamSimulator sim(sessionConfig());
  romscope::RecordingWriter w(path, {"test emulator", "", 60, ""});
  romscope::SimFrame s;
  while (sim.next(&s) && s.time_s < until_s) {
    if (s.time_s < from_s) continue;
    romscope::TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(s.frame);
    f.host_time_ns = static_cast<std::int64_t>(s.time_s * 1e9);
    f.stray_count = static_cast<std::uint8_t>(s.stray_count);
    for (int i = 0; i < s.stray_count; ++i) {
      const auto& p = s.strays[static_cast<std::size_t>(i)];
      auto& m = f.strays[static_cast<std::size_t>(i)];
      m.x_mm = static_cast<float>(p.x());
      m.y_mm = static_cast<float>(p.y());
      m.z_mm = static_cast<float>(p.z());
    }
    w.append(f);
    if (truth) (*truth)[s.frame] = s.truth_clinical_deg;
  }
  w.flush();
  return path.string();
}

// The emulator's stylus, its tip at the origin (ExamConfig::pointer_tip_mm), as pivot writes it.
std::string pointerFile(const fs::path& path, bool with_tip) {
  romscope::PointerDefinition p;
  p.carrier = romscope::ExamConfig::defaultPointer();
  if (with_tip) p.tip_mm = Eigen::Vector3d::Zero();
  romscope::writePointer(path, p);
  return path.string();
}

// The misalignment printed for a carrier ("right humerus    proximal   13.5°  …").
double printedMisalignment(const std::string& out, const std::string& carrier) {
  std::stringstream ss(out);
  std::string line;
  while (std::getline(ss, line)) {
    const auto at = line.find(" " + carrier + " ");
    if (at == std::string::npos || at > 20) continue;
    return std::stod(line.substr(at + carrier.size() + 2));
  }
  FAIL("no misalignment line for " << carrier);
  return 0;
}

struct Setup {
  fs::path dir;
  std::string markerset, pointer, cal;
};

Setup setup(const std::string& name) {
  Setup s;
  s.dir = scratchDir() / name;
  fs::create_directories(s.dir);
  // the marker set the emulator writes for this subject (its carriers' layouts and segments)
  REQUIRE(run("sim --joint elbow --side right --seed 3 --write-static " + s.dir.string()).code ==
          0);
  s.markerset = (s.dir / "markerset.json").string();
  s.pointer = pointerFile(s.dir / "pointer.json", true);
  s.cal = (s.dir / "cal.json").string();
  return s;
}

std::string calibrateArgs(const Setup& s, const std::string& session) {
  return "calibrate " + session + " --markerset " + s.markerset + " --pointer " + s.pointer +
         " --joint elbow --side right --output " + s.cal;
}

}  // namespace

TEST_CASE("calibrate a recorded pointer session; measure with it reads the exam like the truth") {
  const Setup s = setup("calibrate_session");
  const romscope::ExamSimulator sim(sessionConfig());
  const romscope::CalibrationSchedule plan = sim.schedule();
  const std::string session = recordSession(s.dir / "session.rsrec", 0, plan.exam.start_s);
  Result r = run(calibrateArgs(s, session));
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  MESSAGE(r.out);
  CHECK(r.out.find("pointer session: ") != std::string::npos);
  for (const auto& h : plan.holds) CHECK(r.out.find(h.key + " ") != std::string::npos);
  CHECK(r.out.find("functional movement from") != std::string::npos);
  CHECK(r.out.find("sara") != std::string::npos);
  // the misalignment printed per carrier is the emulator's true mounting
  // (within 1°: the examiner touches each landmark 2 mm off, as a technician palpates)
  CHECK(std::abs(printedMisalignment(r.out, "proximal") -
                 sim.misalignmentDeg(romscope::kProximalCarrier)) < 1.0);
  CHECK(std::abs(printedMisalignment(r.out, "distal") -
                 sim.misalignmentDeg(romscope::kDistalCarrier)) < 1.0);
  const romscope::Calibration cal = romscope::loadCalibration(s.cal);
  REQUIRE(cal.segments.size() == 2);
  for (int c = 0; c < 2; ++c) {
    const double err =
        romscope::rotationAngleBetween(cal.segments[static_cast<std::size_t>(c)].anatomical.R,
                                       sim.mounting(c).transpose()) *
        romscope::kDegPerRad;
    MESSAGE("carrier " << c << ": anatomical frame " << err << "° off the truth");
    CHECK(err < 2.0);  // 2 mm palpation error
  }
  REQUIRE(cal.sources.size() == 2);
  CHECK(cal.sources[0].file == session);
  CHECK(cal.sources[0].sha256.size() == 64);

  // the exam that follows, measured with the calibration, against the emulator's truth
  std::map<long, Eigen::Vector3d> truth;
  const std::string exam =
      recordSession(s.dir / "exam.rsrec", plan.exam.start_s, plan.exam.end_s(), &truth);
  const std::string csv = (s.dir / "exam.csv").string();
  r = run("measure --device " + exam + " --replay-speed 0 --calibration " + s.cal +
          " --joint elbow --side right --output " + csv);
  REQUIRE(r.code == 0);
  std::stringstream rows(slurp(csv));
  std::string line;
  std::getline(rows, line);
  REQUIRE(line.find("flexion_extension_deg") != std::string::npos);
  double worst = 0;
  int compared = 0;
  while (std::getline(rows, line)) {
    long frame = 0;
    double t = 0, a[3] = {}, c[3] = {};
    int valid = 0;
    // frame,time_s,angle1_deg,angle2_deg,angle3_deg,valid,<the three clinical angles>,…
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf,%lf,%d,%lf,%lf,%lf", &frame, &t, &a[0], &a[1],
                    &a[2], &valid, &c[0], &c[1], &c[2]) != 9 ||
        valid != 1 || !truth.count(frame))
      continue;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(c[k] - truth[frame][k]));
    ++compared;
  }
  MESSAGE("measure with the session's CAL.json: " << compared << " frames, worst error " << worst
                                                  << "°");
  CHECK(compared > static_cast<int>(truth.size()) * 9 / 10);  // the exam, nearly every frame
  CHECK(worst < 3.0);
}

TEST_CASE("calibrate SESSION.rsrec refusals") {
  const Setup s = setup("calibrate_session_errors");
  const romscope::CalibrationSchedule plan = romscope::ExamSimulator(sessionConfig()).schedule();
  // cut before the third hold: the third landmark is named, with those taken
  Result r =
      run(calibrateArgs(s, recordSession(s.dir / "cut.rsrec", 0, plan.holds[2].hold.start_s)));
  CHECK(r.code == 1);
  CHECK(r.err.find("landmark " + plan.holds[2].key) != std::string::npos);
  CHECK(r.err.find("taken: " + plan.holds[0].key + ", " + plan.holds[1].key) != std::string::npos);
  CHECK(r.err.find("nothing written") != std::string::npos);
  CHECK_FALSE(fs::exists(s.cal));
  // stopped before the functional movement
  r = run(calibrateArgs(s, recordSession(s.dir / "still.rsrec", 0, plan.functional.start_s)));
  CHECK(r.code == 1);
  CHECK(r.err.find("no functional movement of the elbow") != std::string::npos);
  CHECK_FALSE(fs::exists(s.cal));
  const std::string session = recordSession(s.dir / "session.rsrec", 0, plan.exam.start_s);
  // a pointer not pivot-calibrated
  Setup no_tip = s;
  no_tip.pointer = pointerFile(s.dir / "no_tip.json", false);
  r = run(calibrateArgs(no_tip, session));
  CHECK(r.code == 1);
  CHECK(r.err.find("no_tip.json") != std::string::npos);
  CHECK(r.err.find("romscope pivot") != std::string::npos);
  // a file that is not a recording
  spit(s.dir / "garbage.rsrec", "not a recording at all");
  r = run(calibrateArgs(s, (s.dir / "garbage.rsrec").string()));
  CHECK(r.code == 1);
  CHECK(r.err.find("garbage.rsrec") != std::string::npos);
  // a recording without a frame
  {
    romscope::RecordingWriter empty(s.dir / "empty.rsrec", {"test", "", 60, ""});
    empty.flush();
  }
  r = run(calibrateArgs(s, (s.dir / "empty.rsrec").string()));
  CHECK(r.code == 1);
  CHECK(r.err.find("empty.rsrec: holds no complete frame") != std::string::npos);
  // a marker set without layouts
  Setup no_layout = s;
  no_layout.markerset = (s.dir / "labels_only.json").string();
  spit(no_layout.markerset,
       R"({"carriers": [{"name": "proximal", "segment": "humerus", "side": "right"},
                        {"name": "distal", "segment": "forearm", "side": "right"}]})");
  r = run(calibrateArgs(no_layout, session));
  CHECK(r.code == 1);
  CHECK(r.err.find("has no markers_mm") != std::string::npos);
  // a static recording without a pointer: the strays cannot be told apart, the alternatives
  r = run("calibrate " + session + " --markerset " + s.markerset + " --output " + s.cal);
  CHECK(r.code == 1);
  CHECK(r.err.find("unlabelled strays") != std::string::npos);
  CHECK(r.err.find("--pointer") != std::string::npos);
  CHECK(r.err.find("romscope convert") != std::string::npos);
  // usage
  r = run("calibrate " + session + " --markerset " + s.markerset + " --pointer " + s.pointer +
          " --output " + s.cal);
  CHECK(r.code == 2);
  CHECK(r.err.find("--joint and --side") != std::string::npos);
  r = run("calibrate " + (s.dir / "static.trc").string() + " --markerset " + s.markerset +
          " --pointer " + s.pointer + " --output " + s.cal);
  CHECK(r.code == 2);
  CHECK_FALSE(fs::exists(s.cal));
  // the static trial of the same subject still calibrates as before
  r = run("calibrate " + (s.dir / "static.trc").string() + " --markerset " + s.markerset +
          " --output " + s.cal);
  CHECK(r.code == 0);
  CHECK(r.out.find("static trial: ") != std::string::npos);
}
