// romscope pivot: the pivot calibration of a pointer against the emulator's examiner, who holds
// the tip in a divot and rotates the pointer about two axes, and its refusals on bad data.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/calibration/pointer_file.h"
#include "core/io/recording.h"
#include "core/sim/exam_model.h"
#include "run_romscope.h"
#include "support/romscope_child.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::spit;

namespace {

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

// The emulator's pointer, with a chosen true tip written into its file.
std::string pointerFile(const fs::path& path, const Eigen::Vector3d* tip) {
  romscope::PointerDefinition p;
  p.carrier = romscope::ExamConfig::defaultPointer();
  if (tip) p.tip_mm = *tip;
  romscope::writePointer(path, p);
  return path.string();
}

// A recording of the pointer standing still (no rotation) for `frames` frames.
std::string stillRecording(const fs::path& path, int frames) {
  romscope::RecordingWriter w(path, {"test", "", 60, ""});
  const auto def = romscope::ExamConfig::defaultPointer();
  for (int i = 0; i < frames; ++i) {
    romscope::TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(i + 1);
    f.host_time_ns = static_cast<std::int64_t>(i) * 16'666'667;
    for (const auto& m : def.markers_mm) {
      auto& s = f.strays[f.stray_count++];
      s.x_mm = static_cast<float>(m.x() + 10);
      s.y_mm = static_cast<float>(m.y() - 20);
      s.z_mm = static_cast<float>(m.z() - 1400);
    }
    w.append(f);
  }
  w.flush();
  return path.string();
}

// The counts of pivot's summary line ("N frames, M with the pointer (U without 3 of its markers,
// P fitting its layout worse than …)"); all -1 when the line is missing.
struct Collected {
  long frames = -1, posed = -1, unseen = -1, poor_fit = -1;
};

Collected collectedOf(const std::string& err) {
  Collected c;
  const auto line = err.find(" with the pointer (");
  const auto at = line == std::string::npos ? line : err.rfind("romscope pivot: ", line);
  if (at == std::string::npos) return c;
  if (std::sscanf(err.c_str() + at,
                  "romscope pivot: %ld frames, %ld with the pointer (%ld without 3 of its markers, "
                  "%ld fitting",
                  &c.frames, &c.posed, &c.unseen, &c.poor_fit) != 4)
    return {};
  return c;
}

}  // namespace

TEST_CASE("pivot --device sim: RMS under 0.3 mm, the tip within 0.5 mm of the emulator's") {
  const fs::path dir = scratchDir() / "pivot";
  fs::create_directories(dir);
  // the emulator's examiner holds the pointer of the file; its true tip is the file's tip_mm
  const Eigen::Vector3d truth(1.5, -2.0, 0.5);
  const std::string in = pointerFile(dir / "pointer.json", &truth);
  const std::string out = (dir / "calibrated.json").string();
  const Result r = run("pivot --device sim --pointer " + in + " --seconds 6 --output " + out);
  REQUIRE(r.code == 0);
  double rms = 0, max = 0;
  int frames = 0, rejected = 0;
  REQUIRE(std::sscanf(r.out.c_str(), "pivot RMS %lf mm, max %lf mm, %d frames (%d rejected)", &rms,
                      &max, &frames, &rejected) == 4);
  const romscope::PointerDefinition p = romscope::loadPointer(out);
  REQUIRE(p.tip_mm);
  REQUIRE(p.pivot);
  MESSAGE("pivot RMS " << rms << " mm, max " << max << " mm, " << frames << " frames, tip error "
                       << (*p.tip_mm - truth).norm() << " mm");
  CHECK(rms < 0.3);
  // how many frames 6 s hold is the machine's pace; that the solve saw every frame that had the
  // pointer, and that each frame is counted once, is the command's
  const Collected c = collectedOf(r.err);
  CHECK(c.frames > 0);
  CHECK(c.frames == c.posed + c.unseen + c.poor_fit);
  CHECK(frames + rejected == c.posed);
  CHECK(frames >= 30);  // solvePivot's least (PivotOptions::min_frames)
  CHECK((*p.tip_mm - truth).norm() < 0.5);
  CHECK(p.pivot->rms_mm == doctest::Approx(rms).epsilon(0.01));
  CHECK(r.out.find("previous tip_mm was") != std::string::npos);
  CHECK(p.carrier.markers_mm.size() == 5);
}

TEST_CASE("pivot refuses too little rotation, too few frames, bad files") {
  const fs::path dir = scratchDir() / "pivot_errors";
  fs::create_directories(dir);
  const std::string ptr = pointerFile(dir / "pointer.json", nullptr);
  const std::string out = (dir / "out.json").string();
  Result r = run("pivot --device " + stillRecording(dir / "still.rsrec", 200) + " --pointer " +
                 ptr + " --output " + out);
  CHECK(r.code == 1);
  CHECK(r.err.find("refused") != std::string::npos);
  CHECK(r.err.find("rotation") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  r = run("pivot --device " + stillRecording(dir / "short.rsrec", 10) + " --pointer " + ptr +
          " --output " + out);
  CHECK(r.code == 1);
  CHECK(r.err.find("frames") != std::string::npos);
  spit(dir / "bad.json", R"({"markers_mm": [[0, 0, 0], [1, 0, 0]]})");
  r = run("pivot --device sim --pointer " + (dir / "bad.json").string() + " --output " + out);
  CHECK(r.code == 1);
  CHECK(r.err.find("bad.json") != std::string::npos);
  r = run("pivot --device sim --pointer " + ptr);
  CHECK(r.code == 2);
}

// Stopped early, pivot solves what it collected: the result, or a clear refusal (too few frames,
// too little rotation), never a lost run; the exit code is that of the solve, not of the signal.
TEST_CASE("SIGINT and SIGTERM stop pivot cleanly: it solves what it collected") {
  const fs::path dir = scratchDir() / "pivot_signals";
  fs::create_directories(dir);
  const std::string ptr = pointerFile(dir / "pointer.json", nullptr);
  for (const int signal_number : {SIGINT, SIGTERM}) {
    CAPTURE(signal_number);
    const std::string tag = "pivot_sig" + std::to_string(signal_number);
    const fs::path out = dir / (tag + ".json");
    fs::remove(out);
    romscope::test::RomscopeChild child(
        "pivot --device sim --seconds 600 --pointer " + ptr + " --output " + out.string(), dir,
        tag);
    REQUIRE(child.started());
    REQUIRE(child.waitForErr("romscope pivot: /dev/pts/"));  // tracking
    child.signal(signal_number);
    const int code = child.waitForExit();
    const std::string err = child.err();
    CHECK(err.find(" frames, ") != std::string::npos);  // collect() returned: the summary line
    if (code == 0) {
      CHECK(romscope::loadPointer(out.string()).tip_mm.has_value());
    } else {
      CHECK(code == 1);
      CHECK(err.find("refused") != std::string::npos);
      CHECK_FALSE(fs::exists(out));
    }
  }
}
