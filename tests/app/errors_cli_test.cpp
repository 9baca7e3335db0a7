// One error vocabulary on the command line (issue 20.2): for one command per kind, the message is
// "romscope CMD: …" and the exit code is the kind's (core/error/error.h, docs/errors.md).
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/io/recording.h"
#include "run_romscope.h"

namespace {

using romscope::test::Result;
using romscope::test::runRomscope;
using romscope::test::scratchDir;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// The command's one error line: its prefix and the exit code.
void endsWith(const std::string& args, int code, const std::string& prefix,
              const std::string& named) {
  const Result r = runRomscope(args);
  CAPTURE(args);
  CAPTURE(r.err);
  CHECK(r.code == code);
  CHECK(startsWith(r.err, prefix));
  CHECK(r.err.find(named) != std::string::npos);
}

}  // namespace

TEST_CASE("errors: a usage error is 'romscope CMD: …' and exit 2") {
  const std::string trc = (scratchDir() / "never_read.trc").string();
  endsWith("analyze " + trc + " --output -", 2, "romscope analyze: ", "give --sequence");
  endsWith("demo --joint nose", 2, "romscope demo: ", "unknown joint \"nose\"");
  endsWith("sim", 2, "romscope sim: ", "give --pty or --tcp");
  endsWith("grade --joint wrist --rom flexion=50", 2, "romscope grade: ", "missing extension");
  endsWith("--frames 5", 2, "romscope: ", "--frames goes with --screenshot");  // the visualiser
}

TEST_CASE("errors: CLI11's parse errors exit 2 through the same table") {
  const Result r = runRomscope("analyze x.trc --no-such-option --output -");
  CHECK(r.code == 2);
  CHECK(r.err.find("--no-such-option") != std::string::npos);
}

TEST_CASE("errors: an output that is an input is a usage error (exit 2)") {
  const std::string trc = (scratchDir() / "same.trc").string();
  romscope::test::spit(trc, "not a TRC\n");
  endsWith("convert " + trc + " " + trc, 2, "romscope convert: ", trc);
}

TEST_CASE("errors: an input error names the file and exits 1") {
  const std::string missing = (scratchDir() / "missing.trc").string();
  const std::string out = (scratchDir() / "out.c3d").string();
  endsWith("convert " + missing + " " + out, 1, "romscope convert: ", missing);
}

TEST_CASE("errors: a store error exits 1") {
  const std::string db = (scratchDir() / "no_such_store.db").string();
  endsWith("subject list --db " + db, 1, "romscope subject: ", "no store at " + db);
}

TEST_CASE("errors: a device error exits 1") {
  // port 1 on loopback: nothing listens, the connection is refused at once
  const std::string out = (scratchDir() / "never.rsrec").string();
  endsWith("record --device tcp://127.0.0.1:1 --seconds 0.1 --output " + out, 1,
           "romscope record: ", "127.0.0.1:1");
}

namespace {

// A recording of `frames` empty frames (nothing tracked: export writes empty columns).
std::string emptyRecording(const std::string& name, int frames) {
  const std::string path = (scratchDir() / name).string();
  romscope::RecordingWriter w(path, {"test", "", 60, ""});
  for (int i = 0; i < frames; ++i) {
    romscope::TrackerFrame f;
    f.device_frame = static_cast<std::uint32_t>(i + 1);
    f.host_time_ns = static_cast<std::int64_t>(i) * 16'666'667;
    w.append(f);
  }
  w.flush();
  return path;
}

// The whole of standard error is this one line, and the exit code is the kind's: the command
// threw and the guard printed it, once (a command that printed its own error and then threw, or
// that returned a code of its own, would show here).
void endsWithLine(const std::string& args, int code, const std::string& line) {
  const Result r = runRomscope(args);
  CAPTURE(args);
  CHECK(r.code == code);
  CHECK(r.err == line + "\n");
}

}  // namespace

TEST_CASE("errors: export, convert of a recording and make-rom end in the one guard") {
  const std::string carriers = std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json";
  const std::string rec = emptyRecording("guarded.rsrec", 3);
  const std::string txt = (scratchDir() / "o.txt").string();
  // usage (2): the output's extension, the output is an input
  endsWithLine("export " + rec + " --trc " + txt + " --carriers " + carriers, 2,
               "romscope export: " + txt + " must end in .trc or .c3d (it ends in '.txt')");
  const std::string linked = (scratchDir() / "guarded.trc").string();
  std::filesystem::remove(linked);
  std::filesystem::create_hard_link(rec, linked);  // the recording under a marker file's name
  const Result same = runRomscope("export " + rec + " --trc " + linked + " --carriers " + carriers);
  CHECK(same.code == 2);
  CHECK(startsWith(same.err, "romscope export: " + linked + " is the recording"));
  CHECK(std::count(same.err.begin(), same.err.end(), '\n') == 1);
  // input (1): a recording or a carrier file that cannot be read, an output that cannot be written
  const std::string trc = (scratchDir() / "guarded_out.trc").string();
  const std::string missing = (scratchDir() / "no_such.rsrec").string();
  const Result unread =
      runRomscope("export " + missing + " --trc " + trc + " --carriers " + carriers);
  CHECK(unread.code == 1);
  CHECK(startsWith(unread.err, "romscope export: " + missing + ": cannot be opened"));
  CHECK(std::count(unread.err.begin(), unread.err.end(), '\n') == 1);
  const std::string empty = (scratchDir() / "no_carriers.json").string();
  romscope::test::spit(empty, R"({"carriers": []})");
  endsWithLine("export " + rec + " --trc " + trc + " --carriers " + empty, 1,
               "romscope export: " + empty + ": defines no carriers");
  const Result unwritable =
      runRomscope("export " + rec + " --trc /nonexistent/x.trc --carriers " + carriers);
  CHECK(unwritable.code == 1);
  CHECK(startsWith(unwritable.err, "romscope export: /nonexistent/x.trc: cannot be written"));
  CHECK(std::count(unwritable.err.begin(), unwritable.err.end(), '\n') == 1);
  // convert runs export's path for a recording, under its own name
  const Result converted =
      runRomscope("convert " + missing + " " + trc + " --markerset " + carriers);
  CHECK(converted.code == 1);
  CHECK(startsWith(converted.err, "romscope convert: " + missing + ": cannot be opened"));
  CHECK(std::count(converted.err.begin(), converted.err.end(), '\n') == 1);
  // make-rom: no such carrier (1), an output that is --carriers (2)
  endsWithLine("make-rom --carriers " + carriers + " --carrier nothing --output " +
                   (scratchDir() / "x.rom").string(),
               1, "romscope make-rom: " + carriers + ": no carrier named \"nothing\"");
  endsWithLine("make-rom --carriers " + carriers + " --carrier distal --output " + carriers, 2,
               "romscope make-rom: " + carriers +
                   " is --carriers: writing the output there would destroy it; name another file");
}
