// One error vocabulary on the command line (issue 20.2): for one command per kind, the message is
// "romscope CMD: …" and the exit code is the kind's (core/error/error.h, docs/errors.md).
#include <string>

#include <doctest/doctest.h>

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
