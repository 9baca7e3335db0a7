#include "core/records/schema.h"

#include <functional>
#include <vector>

#include "core/records/audit.h"
#include "core/records/rows.h"

namespace romscope::records {
namespace {

using Statements = std::vector<std::string>;

struct Migration {
  int version;
  Statements (*statements)(Dialect d);
  void (*after)(Db& db, const std::string& actor);  // data changes once the DDL is done
};

// Version 1: subjects, exams and their measurements, the audit log. The summary columns of
// exams come first and are repeated in the two listing indexes, so that listing never reads the
// (large) calibration and carrier texts; measurement_count is kept for the same reason.
Statements version1(Dialect d) {
  const std::string key(serialKey(d)), big(bigInt(d)), real(realType(d));
  return {
      "CREATE TABLE schema_version (version INTEGER NOT NULL)",
      "INSERT INTO schema_version (version) VALUES (0)",
      "CREATE TABLE subjects (id TEXT PRIMARY KEY, name TEXT, sex TEXT, birth_year INTEGER, "
      "notes TEXT NOT NULL, created_at TEXT NOT NULL, deleted INTEGER NOT NULL DEFAULT 0)",
      "CREATE TABLE exams (id " + key +
          ", subject TEXT NOT NULL REFERENCES subjects (id), started_at TEXT NOT NULL, "
          "joint TEXT NOT NULL, side TEXT NOT NULL, protocol TEXT NOT NULL, "
          "measurement_count INTEGER NOT NULL, ended_at TEXT NOT NULL, examiner TEXT NOT NULL, "
          "device_model TEXT NOT NULL, device_serial TEXT NOT NULL, "
          "device_firmware TEXT NOT NULL, software_version TEXT NOT NULL, "
          "calibration_sha256 TEXT NOT NULL, notes TEXT NOT NULL, carriers_json TEXT NOT NULL, "
          "calibration_json TEXT NOT NULL)",
      "CREATE INDEX exams_by_subject ON exams (subject, started_at, id, joint, side, protocol, "
      "measurement_count)",
      "CREATE INDEX exams_by_time ON exams (started_at, id, subject, joint, side, protocol, "
      "measurement_count)",
      "CREATE TABLE measurements (id " + key + ", exam_id " + big +
          " NOT NULL REFERENCES exams (id), side TEXT NOT NULL, direction TEXT NOT NULL, "
          "mode TEXT NOT NULL, trial INTEGER NOT NULL, min_deg " +
          real + " NOT NULL, max_deg " + real + " NOT NULL, rom_deg " + real +
          " NOT NULL, sd_deg " + real + " NOT NULL, muscle INTEGER)",
      "CREATE INDEX measurements_by_exam ON measurements (exam_id)",
      "CREATE TABLE audit (seq " + big +
          " PRIMARY KEY, at TEXT NOT NULL, actor TEXT NOT NULL, action TEXT NOT NULL, "
          "entity TEXT NOT NULL, entity_id TEXT NOT NULL, digest TEXT NOT NULL, "
          "prev_hash TEXT NOT NULL, hash TEXT NOT NULL)",
  };
}

// Version 2: the recordings an exam was measured from, and per measurement its quality (valid
// fraction, frames), whether the motion stayed confined to one side of neutral, and when it
// started and how long it took. Old rows get neutral defaults.
Statements version2(Dialect d) {
  const std::string key(serialKey(d)), big(bigInt(d)), real(realType(d));
  const std::string add = "ALTER TABLE measurements ADD COLUMN ";
  return {
      "CREATE TABLE recordings (id " + key + ", exam_id " + big +
          " NOT NULL REFERENCES exams (id), path TEXT NOT NULL, sha256 TEXT NOT NULL, frames " +
          big + " NOT NULL)",
      "CREATE INDEX recordings_by_exam ON recordings (exam_id)",
      add + "valid_fraction " + real + " NOT NULL DEFAULT 0",
      add + "frames " + big + " NOT NULL DEFAULT 0",
      add + "confined INTEGER NOT NULL DEFAULT 0",
      add + "started_at TEXT NOT NULL DEFAULT ''",
      add + "duration_s " + real + " NOT NULL DEFAULT 0",
  };
}

// Version 3: each trial's angle–time trace (min/max buckets, core/exam/trial_trace.h), so a report
// can plot every trial. Exams without traces keep their version 2 digest: nothing to re-digest.
Statements version3(Dialect d) {
  const std::string key(serialKey(d)), big(bigInt(d));
  return {
      "CREATE TABLE trial_traces (id " + key + ", exam_id " + big +
          " NOT NULL REFERENCES exams (id), side TEXT NOT NULL, mode TEXT NOT NULL, "
          "started_at TEXT NOT NULL, bucket_ms INTEGER NOT NULL, buckets TEXT NOT NULL)",
      "CREATE INDEX trial_traces_by_exam ON trial_traces (exam_id)",
  };
}

// Version 4: a bilateral exam's other side keeps the calibration its trials were measured with
// (before, only the injured side's was kept). Exams without one keep their version 3 digest.
Statements version4(Dialect) {
  const std::string add = "ALTER TABLE exams ADD COLUMN ";
  return {
      add + "other_side_calibration_sha256 TEXT NOT NULL DEFAULT ''",
      add + "other_side_calibration_json TEXT NOT NULL DEFAULT ''",
  };
}

// Version 5: the reports this store issued, each by the SHA-256 of its signed PDF, so that
// `romscope verify` can say whether a file is one of them (audited like subjects and exams).
Statements version5(Dialect) {
  return {
      "CREATE TABLE issued_reports (pdf_sha256 TEXT PRIMARY KEY, issued_at TEXT NOT NULL, "
      "actor TEXT NOT NULL, exam_ids TEXT NOT NULL, data_sha256 TEXT NOT NULL, "
      "signer_sha256 TEXT NOT NULL)",
  };
}

// The canonical content of an exam gained fields in version 2, so each exam whose version 1
// digest still matches its audit entry gets an "exam.migrate" entry with its new digest. One
// that does not match keeps its old entry: the migration does not launder an edit, verify()
// still reports it.
void redigestExams(Db& db, const std::string& actor) {
  const LatestDigests latest = walkAudit(db, nullptr);
  for (std::int64_t after = 0, last; (last = examIdAfter(db, after, 500)) != 0; after = last) {
    for (const LoadedExam& x : loadExams(db, after + 1, last)) {
      const std::string id = std::to_string(x.record.id);
      const auto it = latest.find(entityKey("exam", id));
      if (!x.problem.empty() || it == latest.end() || it->second != examDigest(x.record, 1))
        continue;
      appendAudit(db, actor, "exam.migrate", "exam", id, examDigest(x.record, 2));
    }
  }
}

const Migration kMigrations[] = {
    {1, version1, nullptr}, {2, version2, redigestExams}, {3, version3, nullptr},
    {4, version4, nullptr}, {5, version5, nullptr},
};
static_assert(std::size(kMigrations) == Store::kSchemaVersion);

int countTables(Db& db, bool only_ours) {
  int n = 0;
  const std::string ours = only_ours ? " AND table_name = 'schema_version'" : "";
  if (db.dialect == Dialect::Sqlite)
    db.sql << "SELECT count(*) FROM sqlite_master WHERE type = 'table'" +
                  (only_ours ? std::string(" AND name = 'schema_version'") : ""),
        soci::into(n);
  else  // the tables are in the user's own schema, the first of its search_path
    db.sql << "SELECT count(*) FROM information_schema.tables WHERE table_schema = "
              "current_schema()" +
                  ours,
        soci::into(n);
  return n;
}

std::string migrationHint(const Db& db, const std::string& message) {
  if (db.dialect == Dialect::Postgresql &&
      (message.find("permission denied") != std::string::npos ||
       message.find("no schema") != std::string::npos))
    return " (the user needs a schema of its own to keep the tables in: ask the administrator "
           "for CREATE SCHEMA AUTHORIZATION <user>)";
  return "";
}

}  // namespace

int readSchemaVersion(Db& db) {
  return guarded(db, "cannot read the schema version", [&] {
    if (countTables(db, true) == 0) {
      if (countTables(db, false) > 0)
        throw StoreError(db.description +
                         " is not a romscope store (it has tables, but no schema_version)");
      return 0;
    }
    int version = 0;
    soci::indicator ind = soci::i_null;
    db.sql << "SELECT max(version) FROM schema_version", soci::into(version, ind);
    return ind == soci::i_ok ? version : 0;
  });
}

void refuseNewer(const Db& db, int version, int target) {
  if (version > Store::kSchemaVersion)
    throw StoreError(db.description + " was written by a newer romscope (schema " +
                     std::to_string(version) + ", this one reads up to " +
                     std::to_string(Store::kSchemaVersion) + ")");
  if (version > target)
    throw StoreError(db.description + " is at schema " + std::to_string(version) + ", past the " +
                     std::to_string(target) + " asked for");
}

void migrate(Db& db, int target, const std::string& actor) {
  Transaction tx(db, Transaction::Kind::Write);
  int version = readSchemaVersion(db);
  refuseNewer(db, version, target);
  try {
    for (const Migration& m : kMigrations) {
      if (m.version <= version || m.version > target) continue;
      for (const std::string& statement : m.statements(db.dialect)) db.sql << statement;
      db.version = m.version;
      if (m.after) m.after(db, actor);
      db.sql << "UPDATE schema_version SET version = :v", soci::use(m.version);
      version = m.version;
    }
  } catch (const soci::soci_error& e) {
    throw StoreError(db.description + ": cannot migrate the schema to version " +
                     std::to_string(target) + ": " + e.get_error_message() +
                     migrationHint(db, e.get_error_message()));
  }
  tx.commit();
  db.version = version;
}

}  // namespace romscope::records
