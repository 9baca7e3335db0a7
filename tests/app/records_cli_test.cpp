// The subject/exam store from the command line, as a clinic uses it: a subject is added, the
// right elbow measured on the emulator (active, a muscle grade given), the left one added to the
// same exam (passive), the exam found again, shown side by side, exported, followed over
// sessions, verified, and the subject's personal data deleted. Bad input changes nothing.
#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;

namespace {

const fs::path& db() {
  static const fs::path path = [] {
    const fs::path p = scratchDir() / "records" / "romscope.db";
    fs::remove_all(p.parent_path());
    return p;
  }();
  return path;
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args + " --db " + db().string());
}

Result measureElbow(const std::string& side, const std::string& extra,
                    const std::string& subject = "P-001") {
  const auto csv = scratchDir() / ("records_" + side + ".csv");
  return run("measure --device sim --joint elbow --side " + side +
             " --neutral-seconds 1 --seconds 6 --output " + csv.string() + " --subject " + subject +
             " " + extra);
}

const nlohmann::json* findMeasurement(const nlohmann::json& exam, const std::string& side,
                                      const std::string& direction, const std::string& mode) {
  for (const auto& m : exam["measurements"])
    if (m["side"] == side && m["direction"] == direction && m["mode"] == mode) return &m;
  return nullptr;
}

}  // namespace

TEST_CASE("a subject measured on both sides, found again, compared and followed") {
  Result r = run("subject add P-001 --name \"Test Person\" --sex F --birth-year 1980");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto mode = fs::status(db()).permissions() & fs::perms::all;
  CHECK(mode == (fs::perms::owner_read | fs::perms::owner_write));
  r = run("subject add P-001");
  CHECK(r.code == 1);
  CHECK(r.err.find("P-001") != std::string::npos);
  CHECK(run("subject add \"bad id!\"").code != 0);

  r = measureElbow("right", "--muscle flexion=M4,extension=M5");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(r.err.find("exam 1 saved") != std::string::npos);
  r = measureElbow("left", "--exam 1 --passive");
  REQUIRE_MESSAGE(r.code == 0, r.err);

  r = run("exam show 1 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto exam = nlohmann::json::parse(r.out);
  CHECK(exam["subject"] == "P-001");
  CHECK(exam["joint"] == "elbow");
  CHECK(exam["side"] == "right");
  CHECK(exam["protocol"] == "bilateral");
  CHECK(exam["device"]["model"].get<std::string>().find("emulator") != std::string::npos);
  const auto* right_flexion = findMeasurement(exam, "right", "flexion", "active");
  const auto* left_flexion = findMeasurement(exam, "left", "flexion", "passive");
  REQUIRE(right_flexion != nullptr);
  REQUIRE(left_flexion != nullptr);
  CHECK((*right_flexion)["rom_deg"].get<double>() > 90);  // the emulator flexes past 120° by 6 s
  CHECK((*left_flexion)["rom_deg"].get<double>() > 90);
  CHECK((*right_flexion)["muscle"] == "M4");
  // one angle–time trace per side's trial, as long as the trial
  REQUIRE(exam["traces"].size() == 2);
  CHECK(exam["traces"][0]["side"] == "right");
  CHECK(exam["traces"][1]["side"] == "left");
  CHECK(exam["traces"][1]["mode"] == "passive");
  CHECK(exam["traces"][0]["bucket_s"] == 0.05);
  CHECK(exam["traces"][0]["bucket_count"].get<double>() * 0.05 ==
        doctest::Approx((*right_flexion)["duration_s"].get<double>()).epsilon(0.05));
  CHECK((*right_flexion)["sd_deg"].get<double>() > 0);
  CHECK((*right_flexion)["valid_fraction"].get<double>() > 0.9);
  CHECK((*right_flexion)["trial"] == 1);
  CHECK(findMeasurement(exam, "right", "extension", "active") != nullptr);
  CHECK(exam["recordings"].size() == 2);
  for (const auto& rec : exam["recordings"]) CHECK(fs::exists(rec["path"].get<std::string>()));

  r = run("exam show 1");
  CHECK(r.code == 0);
  CHECK(r.out.find("difference") != std::string::npos);
  CHECK(r.out.find("still missing") != std::string::npos);  // 3 trials each, 1 taken
  r = run("exam export 1 --csv");
  CHECK(r.code == 0);
  CHECK(r.out.rfind("exam,subject,started_at,joint,side,direction,mode,trial,", 0) == 0);
  r = run("exam export 1 --json");
  CHECK(r.code == 0);
  CHECK(nlohmann::json::parse(r.out).contains("carriers"));
  r = run("exam list --subject P-001 --json");
  CHECK(r.code == 0);
  CHECK(nlohmann::json::parse(r.out).size() == 1);

  // a second session, then the history of the right elbow
  REQUIRE(measureElbow("right", "").code == 0);
  // the table lists the latest exams (100 unless --limit or --all), saying how many it left out
  r = run("exam list --limit 1");
  CHECK(r.code == 0);
  CHECK(r.out.find("\n2 ") != std::string::npos);
  CHECK(r.out.find("\n1 ") == std::string::npos);
  CHECK(r.err.find("the latest 1 of 2 exams") != std::string::npos);
  r = run("exam list --all");
  CHECK(r.out.find("\n1 ") != std::string::npos);
  CHECK(r.err.empty());
  CHECK(nlohmann::json::parse(run("exam list --json --limit 1").out).size() == 1);
  CHECK(run("exam list --limit 0").code == 2);
  CHECK(run("exam list --limit 1 --all").code == 2);
  const auto png = scratchDir() / "history.png";
  r = run("history --subject P-001 --joint elbow --side right --json --plot " + png.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto history = nlohmann::json::parse(r.out);
  int flexion_points = 0;
  for (const auto& p : history["points"])
    flexion_points += p["direction"] == "flexion" && p["mode"] == "active";
  CHECK(flexion_points == 2);
  CHECK(slurp(png).rfind("\x89PNG", 0) == 0);

  r = run("db verify");
  CHECK_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("OK") != std::string::npos);

  r = run("subject delete P-001");
  CHECK(r.code == 0);
  r = run("subject list --json");
  const auto subjects = nlohmann::json::parse(r.out);
  REQUIRE(subjects.size() == 1);
  CHECK(subjects[0]["deleted"] == true);
  CHECK(subjects[0]["name"].is_null());
  CHECK(run("exam show 1 --json").code == 0);  // the exam stays, pseudonymous
  CHECK(run("db verify").code == 0);
}

TEST_CASE("bad input to the store changes nothing") {
  REQUIRE(run("subject add P-002").code == 0);
  const std::string before = run("exam list --json").out;
  Result r = measureElbow("right", "", "NOPE");
  CHECK(r.code == 1);
  CHECK(r.err.find("no subject \"NOPE\"") != std::string::npos);
  r =
      run("measure --device sim --joint elbow --side right --seconds 1 --output - --subject "
          "P-002 --muscle flexion=M9");
  CHECK(r.code == 2);
  r =
      run("measure --device sim --joint elbow --side right --seconds 1 --output - --subject "
          "P-002 --directions abduction");
  CHECK(r.code == 2);
  CHECK(r.err.find("flexion") != std::string::npos);  // names the directions it has
  CHECK(run("exam list --json").out == before);
  CHECK(run("exam show 999").code == 1);
  r = romscope::test::runRomscope("subject list --db postgresql://nobody@host:notaport/x");
  CHECK(r.code == 1);
  CHECK(r.err.find("port") != std::string::npos);
}

namespace {

// Runs romscope as a user who may not write what root may (nobody), or as this user when it is
// not root: permission bits stop only a non-root writer.
Result runAsNonRoot(const std::string& args) {
  const fs::path io = scratchDir() / "nonroot_io";  // where nobody may write its output
  fs::create_directories(io);
  fs::permissions(io, fs::perms::all);
  const auto out = io / "out.txt", err = io / "err.txt";
  // a copy nobody can reach: the build tree may lie in a folder only its owner may enter
  // (a CI clone in `mktemp -d`, mode 0700)
  const fs::path exe = io / "romscope";
  if (!fs::exists(exe)) fs::copy_file(ROMSCOPE_EXE, exe);
  fs::permissions(exe, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const std::string cmd = exe.string() + " " + args + " >" + out.string() + " 2>" + err.string();
  const pid_t child = ::fork();
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(126);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

TEST_CASE("reading commands on a missing store: 'no store at PATH', nothing created") {
  const fs::path missing = scratchDir() / "typo" / "typo.db";
  const std::string db = " --db " + missing.string();
  const char* readers[] = {"exam list",
                           "exam show 1",
                           "exam export 1 --json",
                           "history --subject P-001 --joint elbow --side right",
                           "grade --exam 1",
                           "report 1 --output ",
                           "db verify",
                           "db info",
                           "subject list"};
  for (const std::string reader : readers) {
    CAPTURE(reader);
    const std::string args =
        reader.rfind("report", 0) == 0 ? reader + (scratchDir() / "r.pdf").string() : reader;
    const Result r = romscope::test::runRomscope(args + db);
    CHECK(r.code != 0);
    CHECK(r.err.find("no store at " + missing.string()) != std::string::npos);
    CHECK_FALSE(fs::exists(missing));
    CHECK_FALSE(fs::exists(missing.parent_path()));
  }
  CHECK_FALSE(fs::exists(scratchDir() / "r.pdf"));
}

TEST_CASE("a read-only store (file 0444, folder 0555) is listed and verified, and left as it was") {
  const fs::path folder = scratchDir() / "readonly_store", path = folder / "romscope.db";
  fs::remove_all(folder);
  REQUIRE(romscope::test::runRomscope("subject add RO-1 --db " + path.string()).code == 0);
  fs::permissions(scratchDir(), fs::perms::others_exec | fs::perms::others_read,
                  fs::perm_options::add);  // nobody reaches the folder
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  const std::string before = slurp(path);
  const std::string db = " --db " + path.string();
  Result r = runAsNonRoot("subject list" + db);
  CHECK_MESSAGE(r.code == 0, r.err);
  CHECK(r.out.find("RO-1") != std::string::npos);
  r = runAsNonRoot("exam list" + db);
  CHECK_MESSAGE(r.code == 0, r.err);
  r = runAsNonRoot("db verify" + db);
  CHECK_MESSAGE(r.code == 0, r.err);
  CHECK(r.out.find("OK") != std::string::npos);
  r = runAsNonRoot("db info" + db);
  CHECK_MESSAGE(r.code == 0, r.err);
  CHECK(r.out.find("1 subjects") != std::string::npos);
  r = runAsNonRoot("subject add RO-2" + db);  // a writer still cannot write there
  CHECK(r.code != 0);
  CHECK(slurp(path) == before);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++entries;
  CHECK(entries == 1);  // no -wal, no -shm left beside it
  fs::permissions(folder, fs::perms::owner_all, fs::perm_options::add);
}
