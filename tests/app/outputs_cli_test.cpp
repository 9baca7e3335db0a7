// No command destroys an input or a recording (issue 18, item 4), as a user would try it: an
// output onto one of the command's inputs (directly, through sub/../, through a hard link) is
// refused with exit 2 and the input untouched; an existing recording is replaced only with
// --overwrite; export checks its extension as convert does; an analyze killed while it writes
// leaves the old CSV whole. A cut C3D is refused with both counts, or read with --allow-truncated.
#include <chrono>
#include <cmath>
#include <csignal>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/io/c3d.h"
#include "core/io/recording.h"
#include "core/io/trc.h"
#include "run_romscope.h"
#include "support/reported_number.h"

namespace fs = std::filesystem;
using romscope::TrcData;
using romscope::test::Result;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p = romscope::test::scratchDir() / "outputs";
    fs::remove_all(p);
    fs::create_directories(p / "sub");
    return p;
  }();
  return d;
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A carrier "forearm" of four markers turning about one axis after the first second.
TrcData forearm(int frames) {
  TrcData t;
  t.data_rate_hz = t.camera_rate_hz = 60;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("forearm_" + std::to_string(i));
  const double layout[4][3] = {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}};
  for (int f = 0; f < frames; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 60.0);
    const double a = f < 60 ? 0.0 : std::fmod((f - 59) * M_PI / 180.0, 2.0);
    for (const auto& m : layout) {
      t.coords_mm.push_back(100 + m[0] * std::cos(a) - m[1] * std::sin(a));
      t.coords_mm.push_back(50 + m[0] * std::sin(a) + m[1] * std::cos(a));
      t.coords_mm.push_back(-1500 + m[2]);
    }
  }
  return t;
}

std::string analyzeArgs(const fs::path& in, const std::string& out) {
  return "analyze " + in.string() + " --distal forearm --sequence ZYX --output " + out;
}

// A small recording written in-process.
void writeRecording(const fs::path& path, int frames) {
  romscope::RecordingWriter w(path, {"test", "", 60, ""});
  for (int i = 0; i < frames; ++i) {
    romscope::TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(i + 1);
    f.host_time_ns = static_cast<std::int64_t>(i) * 16'666'667;
    w.append(f);
  }
}

bool hasEntryStartingWith(const fs::path& folder, const std::string& prefix) {
  DIR* d = ::opendir(folder.c_str());
  if (!d) return false;
  bool found = false;
  while (const dirent* e = ::readdir(d))
    if (std::string(e->d_name).rfind(prefix, 0) == 0) found = true;
  ::closedir(d);
  return found;
}

}  // namespace

TEST_CASE("analyze onto its input is refused, by the same path and through sub/../") {
  const fs::path trc = dir() / "X.trc";
  romscope::writeTrc(trc, forearm(150));
  const std::string before = slurp(trc);
  Result r = run(analyzeArgs(trc, trc.string()));
  CHECK(r.code == 2);
  CHECK(contains(r.err, "is the input FILE"));
  CHECK(slurp(trc) == before);
  r = run(analyzeArgs(trc, (dir() / "sub" / ".." / "X.trc").string()));
  CHECK(r.code == 2);
  CHECK(contains(r.err, "by another path"));
  CHECK(slurp(trc) == before);
  // a carriers file is an input too
  r = run(analyzeArgs(trc, (dir() / "c.json").string()) + " --carriers " +
          (dir() / "c.json").string());
  CHECK(r.code != 0);
  CHECK_FALSE(fs::exists(dir() / "c.json"));
  // and a new CSV is written whole
  r = run(analyzeArgs(trc, (dir() / "X.csv").string()));
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(slurp(dir() / "X.csv").size() > 1000);
}

TEST_CASE("convert and calibrate onto their inputs are refused") {
  const fs::path trc = dir() / "C.trc";
  romscope::writeTrc(trc, forearm(150));
  const std::string before = slurp(trc);
  Result r = run("convert " + trc.string() + " " + (dir() / "sub" / ".." / "C.trc").string());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "is the input IN"));
  CHECK(slurp(trc) == before);
  r = run("calibrate " + trc.string() + " --markerset " + (dir() / "none.json").string() +
          " --output " + trc.string());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "is the static trial"));
  CHECK(slurp(trc) == before);
}

TEST_CASE("export: never onto its recording, and only to .trc or .c3d") {
  const fs::path rec = dir() / "R.rsrec";
  writeRecording(rec, 30);
  const std::string before = slurp(rec);
  const std::string carriers = std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json";
  Result r = run("export " + rec.string() + " --trc " + rec.string() + " --carriers " + carriers);
  CHECK(r.code == 2);
  CHECK(contains(r.err, "must end in .trc or .c3d"));
  fs::create_hard_link(rec, dir() / "R.trc");  // the recording under a marker file's name
  r = run("export " + rec.string() + " --trc " + (dir() / "R.trc").string() + " --carriers " +
          carriers);
  CHECK(r.code == 2);
  CHECK(contains(r.err, "is the recording"));
  CHECK(slurp(rec) == before);
  r = run("export " + rec.string() + " --trc " + (dir() / "o.txt").string() + " --carriers " +
          carriers);
  CHECK(r.code == 2);
  CHECK(contains(r.err, "o.txt must end in .trc or .c3d"));
  CHECK_FALSE(fs::exists(dir() / "o.txt"));
}

TEST_CASE("record and measure --record never write over a recording without --overwrite") {
  const fs::path rec = dir() / "old.rsrec";
  writeRecording(rec, 30);
  const std::string before = slurp(rec);
  Result r = run("record --device sim --seconds 0.5 --output " + rec.string());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "old.rsrec exists: a recording is never written over"));
  CHECK(slurp(rec) == before);
  r = run("measure --device sim --joint elbow --side right --seconds 1 --output - --record " +
          rec.string());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--overwrite"));
  CHECK(slurp(rec) == before);
  r = run("measure --device " + rec.string() + " --distal forearm --output " + rec.string());
  CHECK(r.code == 2);
  CHECK(contains(r.err, "is the --device recording"));
  CHECK(slurp(rec) == before);
  r = run("record --device sim --seconds 0.5 --overwrite --output " + rec.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  // the new recording, whole (how many frames 0.5 s holds is the machine's pace)
  CHECK(static_cast<long>(romscope::readRecording(rec).frames.size()) ==
        romscope::test::reportedNumber(r.err, " frames in"));
  CHECK_FALSE(romscope::readRecording(rec).frames.empty());
  CHECK(romscope::readRecording(rec).header.device != "test");
}

TEST_CASE("a cut C3D: refused with both counts, or read with --allow-truncated and a warning") {
  const std::string whole = romscope::formatC3d(forearm(960), "cut.c3d");
  const fs::path cut = dir() / "cut.c3d";
  spit(cut, whole.substr(0, whole.size() * 6 / 10));
  Result r = run("convert " + cut.string() + " " + (dir() / "cut.trc").string());
  CHECK(r.code == 1);
  CHECK(contains(r.err, "cut.c3d: is truncated: the header says 960 frames, the file holds "));
  CHECK_FALSE(fs::exists(dir() / "cut.trc"));
  r = run("convert " + cut.string() + " " + (dir() / "cut.trc").string() + " --allow-truncated");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.err, "warning: "));
  CHECK(contains(r.err, "the header says 960 frames, the file holds "));
  r = run(analyzeArgs(cut, "-"));
  CHECK(r.code == 1);
  CHECK(contains(r.err, "the header says 960 frames"));
  r = run(analyzeArgs(cut, "-") + " --allow-truncated");
  CHECK(r.code == 0);
  CHECK(contains(r.err, "warning: "));
}

TEST_CASE("an analyze killed while it writes leaves the old CSV whole, byte for byte") {
  const fs::path csv = dir() / "old.csv";
  spit(csv, "the old CSV, kept\n");
  bool killed_mid_write = false;
  // a bigger input each time the child finished before its temporary file was seen
  for (int frames = 100'000; frames <= 1'600'000 && !killed_mid_write; frames *= 4) {
    const fs::path input = dir() / "long.c3d";
    romscope::writeC3d(input, forearm(frames));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(ROMSCOPE_EXE, "romscope", "analyze", input.c_str(), "--distal", "forearm",
              "--sequence", "ZYX", "--output", csv.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // wait for the event (the temporary beside old.csv), with a deadline, not for a time
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    int status = 0;
    bool exited = false;
    while (std::chrono::steady_clock::now() < deadline) {
      if (hasEntryStartingWith(dir(), ".old.csv.tmp")) {
        ::kill(child, SIGKILL);
        break;
      }
      if (::waitpid(child, &status, WNOHANG) == child) {
        exited = true;
        break;
      }
      std::this_thread::yield();
    }
    if (!exited) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      killed_mid_write = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    }
    if (exited) {  // it finished first: the CSV was replaced, whole; try a longer input
      CHECK(slurp(csv).size() > 1000);
      spit(csv, "the old CSV, kept\n");
      continue;
    }
    CHECK(slurp(csv) == "the old CSV, kept\n");
    for (const auto& e : fs::directory_iterator(dir()))  // the temporary a kill leaves
      if (e.path().filename().string().rfind(".old.csv.tmp", 0) == 0) fs::remove(e.path());
  }
  CHECK(killed_mid_write);
}
