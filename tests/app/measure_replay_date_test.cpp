// An exam made by replaying a recording is the recording's exam: it carries the date in the
// .rsrec header (when the frames were recorded), not the replay's (issue 18, item 10).
#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/io/recording.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::runRomscope;
using romscope::test::scratchDir;

TEST_CASE(
    "measure --device FILE.rsrec --subject: the exam and its trial carry the recording's date") {
  const fs::path folder = scratchDir() / "replay_date";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path live = folder / "live.rsrec", old = folder / "old.rsrec";
  const std::string db = " --db " + (folder / "store.db").string();
  REQUIRE(runRomscope("record --device sim --seconds 4 --output " + live.string()).code == 0);
  {  // the same frames, as recorded on another day
    romscope::Recording r = romscope::readRecording(live);
    r.header.started_utc = "2025-03-01T09:00:00Z";
    romscope::RecordingWriter w(old, r.header);
    for (const auto& f : r.frames) w.append(f);
  }
  REQUIRE(runRomscope("subject add D-001" + db).code == 0);
  const Result m = runRomscope("measure --device " + old.string() +
                               " --replay-speed 0 --joint elbow --side right --neutral-seconds 0.5 "
                               "--output " +
                               (folder / "old.csv").string() + " --subject D-001 --record " +
                               (folder / "again.rsrec").string() + db);
  REQUIRE_MESSAGE(m.code == 0, m.err);
  const Result show = runRomscope("exam show 1 --json" + db);
  REQUIRE(show.code == 0);
  const auto exam = nlohmann::json::parse(show.out);
  CHECK(exam["started_at"] == "2025-03-01T09:00:00Z");
  const std::string ended = exam["ended_at"].get<std::string>();
  CHECK(ended.rfind("2025-03-01T09:00:0", 0) == 0);  // the recording's 4 s later, not today
  REQUIRE_FALSE(exam["measurements"].empty());
  for (const auto& t : exam["measurements"]) CHECK(t["started_at"] == "2025-03-01T09:00:00Z");
}
