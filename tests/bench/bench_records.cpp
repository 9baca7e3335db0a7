// The store's targets (SQLite): saving an exam ≤ 20 ms; listing a subject's exams and a history
// query over 10,000 subjects and 100,000 exams ≤ 50 ms and ≤ 20 ms; and what listing all
// 100,000 costs. The large store is filled once with plain SQL in one transaction (no audit
// entries: verify() would object, the queries do not care) and kept in /tmp for later runs.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sqlite3.h>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "core/records/store.h"

namespace {

using namespace romscope;

constexpr int kSubjects = 10000;
constexpr int kExams = 100000;
constexpr int kPerExam = 12;

std::string subjectId(int i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "S%05d", i);
  return buf;
}

// Exam i: subject i mod 10,000, a day apart per round, elbow or knee by round.
std::string startedAt(int i) {
  const int round = i / kSubjects;
  char buf[32];
  std::snprintf(buf, sizeof buf, "2026-%02d-%02dT%02d:%02d:00Z", 1 + round, 1 + (i % 28),
                8 + (i % 10), i % 60);
  return buf;
}

// 12 measurements (both sides, flexion/extension, 3 trials), 1 recording, a 20 kB calibration.
ExamRecord realisticExam(const std::string& subject) {
  ExamRecord e;
  e.subject = subject;
  e.started_at = "2026-05-01T10:00:00Z";
  e.ended_at = "2026-05-01T10:20:00Z";
  e.examiner = "bench";
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Vega", "P9-01234", "7.2.1"};
  e.software_version = "romscope 0.1.0";
  e.calibration.json = "{\"pad\": \"" + std::string(20000, 'x') + "\"}";
  e.calibration.sha256 = std::string(64, 'a');
  e.carriers_json = "{\"carriers\": []}";
  for (Side side : {Side::Left, Side::Right})
    for (const char* direction : {"flexion", "extension"})
      for (int t = 1; t <= 3; ++t) {
        Measurement m;
        m.side = side;
        m.direction = direction;
        m.trial = t;
        m.max_deg = m.rom_deg = 120.0 + t / 3.0;
        m.sd_deg = 1.5;
        m.valid_fraction = 0.99;
        m.frames = 600;
        m.started_at = e.started_at;
        m.duration_s = 10;
        e.measurements.push_back(m);
      }
  e.recordings.push_back({"/data/rec.trc", std::string(64, 'b'), 7200});
  return e;
}

// Plain SQLite, one prepared INSERT per table (SOCI's headers stay out of the bench: see
// core/records/CMakeLists.txt).
class Insert {
 public:
  Insert(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK)
      throw std::runtime_error(sqlite3_errmsg(db));
  }
  ~Insert() { sqlite3_finalize(st_); }
  Insert(const Insert&) = delete;
  Insert& operator=(const Insert&) = delete;
  Insert& text(int i, const std::string& v) {
    sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Insert& integer(int i, long long v) {
    sqlite3_bind_int64(st_, i, v);
    return *this;
  }
  Insert& real(int i, double v) {
    sqlite3_bind_double(st_, i, v);
    return *this;
  }
  void run() {
    if (sqlite3_step(st_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
    sqlite3_reset(st_);
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* st_ = nullptr;
};

void exec(sqlite3* db, const char* sql) {
  if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
    throw std::runtime_error(sqlite3_errmsg(db));
}

void fill(sqlite3* db) {
  Insert subject(db, "INSERT INTO subjects (id, notes, created_at) VALUES (?, '', ?)");
  for (int i = 0; i < kSubjects; ++i)
    subject.text(1, subjectId(i)).text(2, "2026-01-01T00:00:00Z").run();
  Insert exam(db,
              "INSERT INTO exams (id, subject, started_at, joint, side, protocol, "
              "measurement_count, ended_at, examiner, device_model, device_serial, "
              "device_firmware, software_version, calibration_sha256, notes, carriers_json, "
              "calibration_json) VALUES (?, ?, ?, ?, 'left', 'bilateral', ?, '', '', '', '', "
              "'', '', '', '', '', '{}')");
  Insert measurement(db,
                     "INSERT INTO measurements (exam_id, side, direction, mode, trial, min_deg, "
                     "max_deg, rom_deg, sd_deg) VALUES (?, ?, ?, 'active', ?, 0, ?, ?, 1.5)");
  for (int i = 0; i < kExams; ++i) {
    exam.integer(1, i + 1).text(2, subjectId(i % kSubjects)).text(3, startedAt(i));
    exam.text(4, (i / kSubjects) % 2 ? "knee" : "elbow").integer(5, kPerExam).run();
    for (int k = 0; k < kPerExam; ++k) {
      const double rom = 100.0 + (i * kPerExam + k) % 17;
      measurement.integer(1, i + 1).text(2, k < 6 ? "left" : "right");
      measurement.text(3, k % 6 < 3 ? "flexion" : "extension").integer(4, 1 + k % 3);
      measurement.real(5, rom).real(6, rom).run();
    }
  }
}

// The filled store, made once per schema version (its name says which).
const StoreLocation& largeStore() {
  static const StoreLocation location = [] {
    const std::string path = "/tmp/romscope_bench_records_v" +
                             std::to_string(Store::kSchemaVersion) + "_" + std::to_string(kExams) +
                             ".db";
    const StoreLocation l{StoreLocation::Kind::Sqlite, path};
    const long have = static_cast<long>(Store::open(l)->exams(std::nullopt).size());
    if (have == kExams) return l;
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error(path);
    exec(db, "BEGIN IMMEDIATE");
    exec(db, "DELETE FROM measurements; DELETE FROM exams; DELETE FROM subjects");
    fill(db);
    exec(db, "COMMIT");
    exec(db, "ANALYZE");
    sqlite3_close(db);
    return l;
  }();
  return location;
}

void BM_Records_SaveExam(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("romscope-bench-records-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    auto store = Store::open({StoreLocation::Kind::Sqlite, (dir / "save.db").string()});
    store->addSubject({"S1", std::nullopt, std::nullopt, std::nullopt, "", "", false});
    const ExamRecord exam = realisticExam("S1");
    for (auto _ : state) benchmark::DoNotOptimize(store->saveExam(exam));
  }
  std::filesystem::remove_all(dir);
}

// The queries, on either back end's large store.
void listSubject(benchmark::State& state, const StoreLocation& where) {
  auto store = Store::open(where);
  int i = 0;
  for (auto _ : state) {
    const auto exams = store->exams(subjectId(i++ * 7919 % kSubjects));
    benchmark::DoNotOptimize(exams.data());
    state.counters["exams"] = static_cast<double>(exams.size());
  }
}

// every exam, or the latest 100 (what `romscope exam list` shows by default)
void listExams(benchmark::State& state, const StoreLocation& where, ExamQuery query) {
  auto store = Store::open(where);
  for (auto _ : state) {
    const auto exams = store->exams(query);
    benchmark::DoNotOptimize(exams.data());
    state.counters["exams"] = static_cast<double>(exams.size());
  }
}

void history(benchmark::State& state, const StoreLocation& where) {
  auto store = Store::open(where);
  int i = 0;
  for (auto _ : state) {
    const auto h = store->history(subjectId(i++ * 7919 % kSubjects), Joint::Elbow, Side::Left);
    benchmark::DoNotOptimize(h.data());
    state.counters["points"] = static_cast<double>(h.size());
  }
}

void BM_Records_ListExams_Subject(benchmark::State& state) {
  listSubject(state, largeStore());
}
void BM_Records_ListExams_All(benchmark::State& state) {
  listExams(state, largeStore(), {});
}
void BM_Records_ListExams_Latest100(benchmark::State& state) {
  listExams(state, largeStore(), {std::nullopt, 100});
}
void BM_Records_History(benchmark::State& state) {
  history(state, largeStore());
}

// PostgreSQL: the same queries on a server that tests/tools/bench_records_postgresql.sh starts
// and fills (10,000 subjects, 100,000 exams, server-side); registered only when
// ROMSCOPE_BENCH_PG names it. Saving runs last, so the listings see exactly 100,000 exams.
const bool kPostgresqlRegistered = [] {
  const char* dsn = std::getenv("ROMSCOPE_BENCH_PG");
  if (!dsn || !*dsn) return false;
  const StoreLocation pg = resolveStoreLocation(dsn);
  const auto add = [](const char* name, auto fn) {
    benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kMillisecond);
  };
  add("BM_Records_ListExams_Subject_Postgresql",
      [pg](benchmark::State& st) { listSubject(st, pg); });
  add("BM_Records_ListExams_All_Postgresql", [pg](benchmark::State& st) { listExams(st, pg, {}); });
  add("BM_Records_ListExams_Latest100_Postgresql", [pg](benchmark::State& st) {
    listExams(st, pg, {std::nullopt, 100});
  });
  add("BM_Records_History_Postgresql", [pg](benchmark::State& st) { history(st, pg); });
  add("BM_Records_SaveExam_Postgresql", [pg](benchmark::State& st) {
    auto store = Store::open(pg);
    const ExamRecord exam = realisticExam(subjectId(0));
    for (auto _ : st) benchmark::DoNotOptimize(store->saveExam(exam));
  });
  return true;
}();

}  // namespace

BENCHMARK(BM_Records_SaveExam)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Records_ListExams_Subject)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Records_ListExams_All)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Records_ListExams_Latest100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Records_History)->Unit(benchmark::kMillisecond);
