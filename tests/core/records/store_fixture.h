#pragma once
// Shared by the records tests: a fresh store per test on each back end, raw SQL behind the
// store's back, and a realistic exam.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/records/sql.h"
#include "core/records/store.h"

namespace romscope::test {

// A folder of its own under the system's temporary folder, removed afterwards.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("romscope-records-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Raw SQL on the store's database, as someone with the file or the password could run it.
inline void rawSql(const StoreLocation& location, const std::string& sql) {
  auto db = records::connect(location);
  db->sql << sql;
}

inline long rawCount(const StoreLocation& location, const std::string& table) {
  auto db = records::connect(location);
  long long n = 0;
  db->sql << "SELECT count(*) FROM " + table, soci::into(n);
  return static_cast<long>(n);
}

// The PostgreSQL server of ROMSCOPE_TEST_PG (tests/tools/with_postgres.sh), its tables dropped.
inline std::optional<StoreLocation> freshPostgres() {
  const char* dsn = std::getenv("ROMSCOPE_TEST_PG");
  if (!dsn || !*dsn) {
    static bool told = false;
    if (!told)
      MESSAGE(
          "PostgreSQL passes skipped: ROMSCOPE_TEST_PG is not set "
          "(ctest -R records_postgresql sets it)");
    told = true;
    return std::nullopt;
  }
  const StoreLocation location = resolveStoreLocation(dsn);
  auto db = records::connect(location);
  db->sql << "SET client_min_messages = warning";
  db->sql << "DROP TABLE IF EXISTS issued_reports, trial_traces, recordings, measurements, audit, "
             "exams, subjects, "
             "schema_version CASCADE";
  return location;
}

// Runs body once per back end, each in a doctest subcase that subcases in body nest under: on a
// new SQLite file, then on the emptied PostgreSQL schema of ROMSCOPE_TEST_PG when it is set.
inline void forEachBackend(const std::function<void(const StoreLocation&)>& body) {
  SUBCASE("SQLite") {
    const TempDir dir;
    body({StoreLocation::Kind::Sqlite, (dir.path() / "romscope.db").string()});
  }
  SUBCASE("PostgreSQL") {
    if (const auto location = freshPostgres()) body(*location);
  }
}

// verify()'s problems, one per line (for CAPTURE).
inline std::string problemsOf(const VerifyReport& r) {
  std::string s;
  for (const std::string& p : r.problems) s += p + "\n";
  return s;
}

inline SubjectRecord subjectNamed(const std::string& id) {
  SubjectRecord s;
  s.id = id;
  return s;
}

// A bilateral elbow exam: flexion/extension, active and passive, `trials` trials each, on both
// sides, with doubles that need all 17 digits, one recording and a 20 kB calibration.
inline ExamRecord sampleExam(const std::string& subject, const std::string& started_at,
                             int trials = 2) {
  ExamRecord e;
  e.subject = subject;
  e.started_at = started_at;
  e.ended_at = started_at.substr(0, 14) + "59:59Z";
  e.examiner = "Dr. Ålund";
  e.joint = Joint::Elbow;
  e.side = Side::Left;
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Vega", "P9-01234", "7.2.1"};
  e.software_version = "romscope 0.1.0";
  e.calibration.json =
      "{\"format\": \"romscope-calibration\", \"pad\": \"" + std::string(20000, 'x') + "\"}\n";
  e.calibration.sha256 = std::string(64, 'a');
  e.carriers_json = "{\"carriers\": []}";
  e.notes = "after 6 weeks; \"quoted\" and 'single'";
  int k = 0;
  for (Side side : {Side::Left, Side::Right})
    for (const char* direction : {"flexion", "extension"})
      for (ExamMode mode : {ExamMode::Active, ExamMode::Passive})
        for (int t = 1; t <= trials; ++t, ++k) {
          Measurement m;
          m.side = side;
          m.direction = direction;
          m.mode = mode;
          m.trial = t;
          m.min_deg = -0.1 - k / 3.0;
          m.max_deg = 120.0 + k * 0.1 + 1e-13;
          m.rom_deg = 100.0 + k / 7.0;
          m.confined = (k % 3) == 0;
          m.sd_deg = 1.0 / 3.0 + k;
          if (k % 2) m.muscle = k % 6;
          m.valid_fraction = 0.987654321012345;
          m.frames = 1200 + k;
          m.started_at = started_at;
          m.duration_s = 4.25 + k;
          e.measurements.push_back(m);
        }
  e.recordings.push_back({"/data/rec/" + subject + ".trc", std::string(64, 'b'), 1800});
  return e;
}

// Runs f in a forked child (which opens its own Store); exit status 0 when f returned true.
inline pid_t startChild(const std::function<bool()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    bool ok = false;
    try {
      ok = f();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child %d: %s\n", static_cast<int>(::getpid()), e.what());
    }
    ::_exit(ok ? 0 : 1);
  }
  return pid;
}

// The child's exit status; -1 when it did not exit normally.
inline int waitChild(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace romscope::test
