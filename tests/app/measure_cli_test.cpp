// The live commands as a user runs them: measure against the built-in emulator, record → export
// → analyze, replay through the same pipeline, `romscope sim --pty` driven by `romscope measure`
// from another process, and bad devices, files and arguments.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/recording.h"
#include "run_romscope.h"
#include "support/negative_zero.h"
#include "support/reported_number.h"
#include "support/romscope_child.h"
#include "support/wait_until.h"

namespace fs = std::filesystem;

namespace {

using romscope::test::reportedNumber;
using romscope::test::Result;
using romscope::test::slurp;

fs::path dir() {
  return romscope::test::scratchDir();
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

const std::string kCarriers = std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json";
const std::string kElbow =
    " --carriers " + kCarriers + " --distal distal --proximal proximal --joint elbow --side right";

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::stringstream ss(csv);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // an empty last cell
    out.push_back(cells);
  }
  return out;
}

// frames in the recording so far (0 while it does not exist or has no complete header)
std::size_t recordedFrames(const fs::path& path) {
  try {
    return romscope::readRecording(path).frames.size();
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

TEST_CASE("measure --device sim: one row per tracker frame, tracker frame numbers, a recording") {
  const fs::path csv = dir() / "live.csv", rec = dir() / "live.rsrec";
  const Result r =
      run("measure --device sim" + kElbow + " --neutral-seconds 1 --seconds 4 --output " +
          csv.string() + " --record " + rec.string());
  REQUIRE(r.code == 0);
  const auto t = rows(slurp(csv));
  REQUIRE(t.size() > 1);
  CHECK(t[0][0] == "frame");
  CHECK(t[0][1] == "time_s");
  CHECK(t[0][6] == "flexion_extension_deg");
  // every frame the session delivered is a row, and is in the recording: the same frames, in order
  const long written = reportedNumber(r.err, " frames written, ");
  CHECK(static_cast<long>(t.size()) - 1 == written);
  const romscope::Recording recording = romscope::readRecording(rec);
  REQUIRE(recording.frames.size() == t.size() - 1);
  long previous = -1, valid = 0;
  double max_flexion = -1e9;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const long frame = std::stol(t[i][0]);
    CHECK(frame > previous);  // the tracker's own counter, never repeated
    CHECK(frame == static_cast<long>(recording.frames[i - 1].device_frame));
    previous = frame;
    if (t[i][5] == "1") {
      ++valid;
      max_flexion = std::max(max_flexion, std::stod(t[i][6]));
    }
  }
  CHECK(std::stod(t.back()[1]) <= 4.0);  // no row past --seconds
  CHECK(valid == reportedNumber(r.err, " valid;"));
  CHECK(valid >= static_cast<long>(t.size()) - 5);
  CHECK(max_flexion > 20);  // the subject has begun to flex
  CHECK(r.err.find("neutral pose from") != std::string::npos);
  CHECK(r.err.find("0 dropped") != std::string::npos);
  // the live line (one a status off a terminal) signs what it shows: a trial's extent starts
  // "[+0, +0]", a reading of -0.02 is "+0.0°" (it showed "[-0, +0]" and "-0.0°")
  std::istringstream status(r.err);
  int angle_lines = 0;
  for (std::string line; std::getline(status, line);) {
    const bool live =
        line.find(" Hz  markers ") != std::string::npos && line.find("° [") != std::string::npos;
    if (!live && line.find("° (frame ") == std::string::npos) continue;  // the summary's extents
    angle_lines += live ? 1 : 0;
    CAPTURE(line);
    CHECK_FALSE(romscope::test::showsNegativeZero(line));
  }
  CHECK(angle_lines >= 2);

  // the recording replays through the same pipeline to the same angles
  const fs::path replay = dir() / "replay.csv";
  const Result p = run("measure --device " + rec.string() + " --replay-speed 0" + kElbow +
                       " --neutral-seconds 1 --output " + replay.string());
  REQUIRE(p.code == 0);
  const auto u = rows(slurp(replay));
  REQUIRE(u.size() >= t.size());
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(u[i][6] == t[i][6]);
}

TEST_CASE("record, export to TRC, analyze; a truncated recording still exports") {
  const fs::path rec = dir() / "rec.rsrec", trc = dir() / "rec.trc", csv = dir() / "rec.csv";
  const Result recorded = run("record --device sim --seconds 2 --output " + rec.string());
  REQUIRE(recorded.code == 0);
  const long frames = reportedNumber(recorded.err, " frames in");
  REQUIRE(frames > 0);
  CHECK(static_cast<long>(romscope::readRecording(rec).frames.size()) == frames);
  Result e = run("export " + rec.string() + " --trc " + trc.string() + " --carriers " + kCarriers);
  REQUIRE(e.code == 0);
  CHECK(reportedNumber(e.err, " frames, ") == frames);  // every recorded frame exported
  CHECK(slurp(trc).find("distal_4") != std::string::npos);
  Result a = run("analyze " + trc.string() +
                 " --distal distal --proximal proximal --joint elbow --side right --output " +
                 csv.string());
  CHECK(a.code == 0);
  CHECK(static_cast<long>(rows(slurp(csv)).size()) - 1 == frames);  // a row per frame

  fs::resize_file(rec, fs::file_size(rec) - 10);  // a crash cut the last frame
  e = run("export " + rec.string() + " --trc " + trc.string() + " --carriers " + kCarriers);
  CHECK(e.code == 0);
  CHECK(e.err.find("truncated") != std::string::npos);
}

TEST_CASE("romscope sim --pty in one process, romscope measure on its device path in another") {
  const fs::path sim_out = dir() / "sim_out.txt", sim_err = dir() / "sim_err.txt";
  const std::string cmd = std::string(ROMSCOPE_EXE) + " sim --pty --seconds 8 >" +
                          sim_out.string() + " 2>" + sim_err.string() + " &";
  REQUIRE(std::system(cmd.c_str()) == 0);
  // the emulator's first line is its device path
  REQUIRE(
      romscope::test::waitUntil([&] { return slurp(sim_out).find('\n') != std::string::npos; }));
  const std::string first = slurp(sim_out);
  const std::string path = first.substr(0, first.find('\n'));
  REQUIRE(path.rfind("/dev/pts/", 0) == 0);
  const fs::path csv = dir() / "pty.csv";
  const Result r = run("measure --device " + path + kElbow +
                       " --neutral-seconds 1 --seconds 2 --output " + csv.string());
  CHECK(r.code == 0);
  const long written = reportedNumber(r.err, " frames written, ");
  CHECK(written > 0);
  CHECK(static_cast<long>(rows(slurp(csv)).size()) - 1 == written);
  CHECK(r.err.find("tracking: " + path) != std::string::npos);
}

TEST_CASE("bad devices, carriers and arguments: a clear message and the right exit code") {
  Result r = run("measure --device /dev/romscope-no-such-port" + kElbow + " --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("/dev/romscope-no-such-port") != std::string::npos);
  r = run("measure --device sim --carriers " + kCarriers +
          " --distal forearm --sequence ZYX --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("no carrier named \"forearm\"") != std::string::npos);
  r = run("measure --device sim --carriers " + kCarriers + " --distal distal --output -");
  CHECK(r.code == 2);
  r = run("measure --device sim" + kElbow + " --tools /nonexistent.rom --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("/nonexistent.rom") != std::string::npos);
  r = run("export " + (dir() / "nothing.rsrec").string() + " --trc x.trc --carriers " + kCarriers);
  CHECK(r.code == 1);
  CHECK(r.err.find("nothing.rsrec") != std::string::npos);
  r = run("sim");
  CHECK(r.code == 2);
  r = run("record --device sim --seconds 0 --output x.rsrec");
  CHECK(r.code == 2);
}

TEST_CASE("tool mode from the command line: make-rom, then measure with --tools") {
  const fs::path rom = dir() / "distal.rom", csv = dir() / "tools.csv";
  REQUIRE(
      run("make-rom --carriers " + kCarriers + " --carrier distal --output " + rom.string()).code ==
      0);
  CHECK(fs::file_size(rom) == 752);
  const Result r = run("measure --device sim" + kElbow + " --tools " + rom.string() +
                       " --neutral-seconds 1 --seconds 2 --output " + csv.string());
  REQUIRE(r.code == 0);
  const auto t = rows(slurp(csv));
  REQUIRE(t.size() > 1);
  CHECK(static_cast<long>(t.size()) - 1 == reportedNumber(r.err, " frames written, "));
  long valid = 0;
  for (std::size_t i = 1; i < t.size(); ++i) valid += t[i][5] == "1" ? 1 : 0;
  CHECK(valid > static_cast<long>(t.size()) - 5);
  CHECK(run("make-rom --carriers " + kCarriers + " --carrier nothing --output x.rom").code == 1);
}

TEST_CASE("SIGINT and SIGTERM stop measure cleanly: every row flushed, the exam saved") {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    CAPTURE(signal_number);
    const std::string tag = "measure_sig" + std::to_string(signal_number);
    const fs::path csv = dir() / (tag + ".csv"), db = dir() / (tag + ".db");
    fs::remove(db);
    REQUIRE(run("subject add SIG-1 --db " + db.string()).code == 0);
    romscope::test::RomscopeChild child("measure --device sim" + kElbow +
                                            " --neutral-seconds 1 --subject SIG-1 --db " +
                                            db.string() + " --output " + csv.string(),
                                        dir(), tag);
    REQUIRE(child.started());
    REQUIRE(child.waitForErr("neutral pose from"));  // the trial runs
    child.signal(signal_number);
    CHECK(child.waitForExit() == 0);
    const std::string err = child.err();
    CHECK(err.find("frames written") != std::string::npos);
    CHECK(err.find("exam 1 saved for subject SIG-1") != std::string::npos);
    const auto t = rows(slurp(csv));
    CHECK(static_cast<long>(t.size()) - 1 == reportedNumber(err, " frames written, "));
    CHECK(t.back().size() == t.front().size());  // the last row is complete
    CHECK(run("exam show 1 --db " + db.string()).code == 0);
  }
}

TEST_CASE("SIGINT and SIGTERM stop record cleanly: the recording holds every frame to the stop") {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    CAPTURE(signal_number);
    const std::string tag = "record_sig" + std::to_string(signal_number);
    const fs::path rec = dir() / (tag + ".rsrec");
    fs::remove(rec);
    romscope::test::RomscopeChild child(
        "record --device sim --seconds 600 --output " + rec.string(), dir(), tag);
    REQUIRE(child.started());
    // the file appears with frames in it (flushed twice a second)
    REQUIRE(romscope::test::waitUntil([&] { return recordedFrames(rec) >= 30; }));
    child.signal(signal_number);
    CHECK(child.waitForExit() == 0);
    // every frame the session delivered is in the file: what the writer counts and what the
    // session handed it (a writer dropping frames, counted or not, fails one of the two)
    const long said = reportedNumber(child.err(), " frames in");
    CHECK(said == reportedNumber(child.err(), " delivered"));
    const romscope::Recording recording = romscope::readRecording(rec);
    CHECK_FALSE(recording.truncated);
    CHECK(recording.frames.size() >= 30);
    CHECK(static_cast<long>(recording.frames.size()) == said);
  }
}

TEST_CASE("measure: a subject never still enough for the neutral still gets every row, invalid") {
  // One carrier on the swaying emulator, the window's limit 0.2°: under the frame-to-frame
  // rotation the marker noise alone gives one carrier (SD about 0.2° per axis), so no 1 s window
  // completes whatever the sway does. (At the default 1.5°, a window at the sway's turning point
  // could: the forearm sways about 3° over 2–3 s, and where the sway is when tracking starts
  // depends on how long the start-up took; at load 14 it was met.)
  const fs::path csv = dir() / "never_still.csv";
  const Result r = run("measure --device sim --carriers " + kCarriers +
                       " --distal distal --joint elbow --side right --mode paper "
                       "--neutral-seconds 1 --stillness-deg 0.2 --seconds 2 --output " +
                       csv.string());
  REQUIRE(r.code == 0);
  CHECK(r.err.find("no neutral pose") != std::string::npos);
  const auto table = rows(slurp(csv));
  REQUIRE(table.size() > 1);
  CHECK(static_cast<long>(table.size()) - 1 == reportedNumber(r.err, " frames written, "));
  const auto& header = table.front();
  std::size_t valid = 0, reason = 0;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "valid") valid = k;
    if (header[k] == "invalid_reason") reason = k;
  }
  REQUIRE(reason > 0);
  for (std::size_t i = 1; i < table.size(); ++i) {
    CHECK(table[i][valid] == "0");
    CHECK(table[i][reason] == "no_neutral");
  }
}

// The CSV is written beside its target and renamed into place at the end (AtomicOutputFile): a
// killed measure leaves the older CSV whole, its own rows in the temporary beside it.
namespace {
fs::path csvTemporary(const fs::path& csv) {
  for (const auto& entry : fs::directory_iterator(csv.parent_path()))
    if (entry.path().filename().string().rfind("." + csv.filename().string() + ".tmp", 0) == 0)
      return entry.path();
  return {};
}
}  // namespace

TEST_CASE("measure killed with SIGKILL: an older CSV stays whole, the rows and recording kept") {
  const fs::path csv = dir() / "sigkill.csv", rec = dir() / "sigkill.rsrec";
  fs::remove(rec);
  if (const fs::path old_temp = csvTemporary(csv); !old_temp.empty()) fs::remove(old_temp);
  const std::string older = "frame,time_s\n1,0.0\n";  // an earlier run's CSV
  std::ofstream(csv, std::ios::binary) << older;
  romscope::test::RomscopeChild child("measure --device sim" + kElbow +
                                          " --neutral-seconds 1 --output " + csv.string() +
                                          " --record " + rec.string(),
                                      dir(), "sigkill");
  REQUIRE(child.started());
  // killed once the temporary and the recording hold more than a second of frames
  fs::path temp;
  REQUIRE(romscope::test::waitUntil([&] {
    temp = csvTemporary(csv);
    return !temp.empty() && rows(slurp(temp)).size() > 60 && recordedFrames(rec) > 60;
  }));
  child.signal(SIGKILL);
  CHECK(child.waitForExit() == 128 + SIGKILL);
  CHECK(slurp(csv) == older);  // not half a CSV over the old one
  // what was flushed before the kill is in the temporary
  const auto t = rows(slurp(temp));
  CHECK(t.size() > 60);
  const romscope::Recording recording =
      romscope::readRecording(rec);  // opens whole up to its last flushed frame
  CHECK(recording.frames.size() > 60);
  // the header names the device as VER did, and the rate set on it
  CHECK(recording.header.device.find("S/N P6-") != std::string::npos);
  CHECK(recording.header.firmware.find("Polaris") != std::string::npos);
  CHECK(recording.header.rate_hz == 60);
  fs::remove(temp);

  // a run that ends replaces the older CSV whole and leaves no temporary
  const Result r = run("measure --device sim" + kElbow +
                       " --neutral-seconds 1 --seconds 2 --output " + csv.string());
  REQUIRE(r.code == 0);
  const std::string replaced = slurp(csv);
  CHECK(replaced != older);
  CHECK(rows(replaced).size() > 1);  // the header and rows (how many: the machine's pace)
  CHECK(rows(replaced).back().size() == rows(replaced).front().size());
  CHECK(csvTemporary(csv).empty());
}

TEST_CASE("measure: the angle file failing mid-run still saves the exam, and exits 1") {
  if (!fs::exists("/dev/full")) return;
  const fs::path db = dir() / "full.db";
  REQUIRE(run("subject add FULL-1 --db " + db.string()).code == 0);
  const Result r = run("measure --device sim" + kElbow +
                       " --neutral-seconds 1 --seconds 3 --subject FULL-1 --db " + db.string() +
                       " --output /dev/full");
  CHECK(r.code == 1);
  CHECK(r.err.find("/dev/full") != std::string::npos);
  CHECK(r.err.find("exam 1 saved") != std::string::npos);
  CHECK(run("exam show 1 --db " + db.string()).code == 0);
}

// An uncalibrated two-carrier exam on carriers strapped on 25° off the anatomy: the carrying angle
// swings with flexion, and measure says the carriers are probably misaligned (docs/readings.md);
// on carriers put on straight it says nothing.
TEST_CASE("measure --device sim: misaligned carriers are named, aligned ones are not") {
  const fs::path csv = dir() / "misaligned.csv";
  Result r = run("measure --device sim" + kElbow + " --neutral-seconds 1 --seconds 7 --output " +
                 csv.string());
  REQUIRE(r.code == 0);
  CHECK_MESSAGE(r.err.find("warning: carrying angle swung") != std::string::npos, r.err);
  CHECK(r.err.find("probably misaligned with the anatomy") != std::string::npos);
  r = run("measure --device sim" + kElbow + " --misalign-deg 0 --neutral-seconds 1 --seconds 7 " +
          "--output " + csv.string());
  REQUIRE(r.code == 0);
  CHECK_MESSAGE(r.err.find("probably misaligned") == std::string::npos, r.err);
}
