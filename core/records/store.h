#pragma once
// The subject/exam store: one data-access layer with two back ends through SOCI — an SQLite file
// (default $XDG_DATA_HOME/romscope/romscope.db, WAL, created 0600) and a shared PostgreSQL server
// (postgresql://USER@HOST:PORT/DBNAME; the tables live in the user's own schema, the first of its
// search_path). The schema is versioned and migrated forward on open; every change is one
// transaction and appends to a hash-chained audit log, so an edit behind the store's back is
// found by verify().
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error/error.h"
#include "core/exam/exam_record.h"

namespace romscope {

// A store that cannot be opened or used (bad DSN, newer schema, I/O); the message says which.
class StoreError : public Error {
 public:
  explicit StoreError(const std::string& what) : Error(ErrorKind::Store, what) {}
};

struct SubjectRecord {
  std::string id;  // pseudonymous ID, 1–64 of [A-Za-z0-9._-]
  std::optional<std::string> name;
  std::optional<char> sex;  // 'F' or 'M'
  std::optional<int> birth_year;
  std::string notes;
  std::string created_at;  // ISO 8601 UTC
  bool deleted = false;    // personal fields and recordings removed; the ID and exams remain
};

struct ExamSummary {
  std::int64_t id = 0;
  std::string subject;
  std::string started_at;
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  Protocol protocol = Protocol::Unilateral;
  int measurements = 0;
};

// One session's ROM in one direction (the best trial) for history().
struct HistoryPoint {
  std::int64_t exam = 0;
  std::string started_at;
  std::string direction;
  ExamMode mode = ExamMode::Active;
  double rom_deg = 0;
  double sd_deg = 0;
  int trials = 0;
};

struct VerifyReport {
  bool ok = true;
  long audit_entries = 0;
  long checked_rows = 0;
  std::vector<std::string> problems;  // "audit entry 17: hash does not match", "exam 4: …"
};

// Which exams to list: a subject's or everyone's; all of them, or the latest `limit`.
struct ExamQuery {
  std::optional<std::string> subject;
  std::optional<std::size_t> limit;
};

// A report PDF the store issued (schema version 5): the SHA-256 of the signed file as written,
// with what it reports and who signed it; kept in the audit chain.
struct IssuedReport {
  std::string pdf_sha256;
  std::string issued_at;  // ISO 8601 UTC
  std::string actor;
  std::vector<std::int64_t> exam_ids;
  std::string data_sha256;    // reportDataDigest of the exams, as stamped in the PDF
  std::string signer_sha256;  // the signing certificate's SHA-256 fingerprint
};

struct StoreLocation {
  enum class Kind { Sqlite, Postgresql } kind = Kind::Sqlite;
  std::string path_or_dsn;
};
// --db PATH or postgresql://USER@HOST:PORT/DBNAME; empty: $ROMSCOPE_DB, else
// $XDG_DATA_HOME/romscope/romscope.db (~/.local/share when unset). Throws StoreError when
// malformed.
StoreLocation resolveStoreLocation(const std::string& option);

class Store {
 public:
  static constexpr int kSchemaVersion = 5;

  // How a command opens the store. Create (writers): the SQLite file and its folder are made
  // where missing, the schema migrated. Existing: the same, but a missing store is refused ("no
  // store at PATH"). ReadOnly (readers): a missing or empty store is refused, nothing is written
  // (no migration: an older schema is read as it is; no journal change); SQLite is opened
  // read-only (immutable where the file or its folder may not be written and no WAL is pending),
  // PostgreSQL in read-only transactions; a write through it throws StoreError.
  enum class Access { Create, Existing, ReadOnly };

  // Opens and (unless ReadOnly) migrates to kSchemaVersion. A store of a newer version is
  // refused before anything is written.
  static std::unique_ptr<Store> open(const StoreLocation& location, const std::string& actor = "",
                                     Access access = Access::Create);
  // For tests: open without migrating past `version` (a store as an older romscope left it).
  static std::unique_ptr<Store> openAtVersion(const StoreLocation& location, int version);
  virtual ~Store() = default;

  virtual int schemaVersion() = 0;
  virtual std::string description() const = 0;  // "SQLite /path/romscope.db" (no password)

  // Subjects. add: StoreError if the ID exists. remove: clears name, sex, birth year, notes and
  // the subject's recordings (files are not touched), keeps the ID, exams and an audit entry.
  virtual void addSubject(const SubjectRecord& subject) = 0;
  virtual std::optional<SubjectRecord> subject(const std::string& id) = 0;
  virtual std::vector<SubjectRecord> subjects() = 0;
  virtual void removeSubject(const std::string& id) = 0;

  // Exams. save: one transaction (exam, measurements, recordings, audit); returns the new ID.
  // The subject must exist. update: replaces measurements and recordings of an existing exam
  // (a second side added to a bilateral exam), audited the same way.
  virtual std::int64_t saveExam(const ExamRecord& exam) = 0;
  virtual void updateExam(const ExamRecord& exam) = 0;
  virtual std::optional<ExamRecord> exam(std::int64_t id) = 0;
  // Summaries in time order: every exam (of a subject, or all), or the latest query.limit.
  virtual std::vector<ExamSummary> exams(const ExamQuery& query) = 0;
  std::vector<ExamSummary> exams(const std::optional<std::string>& subject) {
    return exams(ExamQuery{subject, std::nullopt});
  }
  virtual std::size_t examCount(const std::optional<std::string>& subject) = 0;
  virtual std::vector<HistoryPoint> history(const std::string& subject, Joint joint, Side side) = 0;

  // Integrity check of the database plus the audit chain and every row's recorded digest.
  virtual VerifyReport verify() = 0;

  // Reports. record: one transaction with its audit entry (a store before version 5 keeps none:
  // StoreError). issuedReport: by the PDF's SHA-256; nullopt when this store did not issue it.
  virtual void recordIssuedReport(const IssuedReport& report) = 0;
  virtual std::optional<IssuedReport> issuedReport(const std::string& pdf_sha256) = 0;
  virtual std::size_t issuedReportCount() = 0;
  // When the subject's personal data were deleted (its audit entry's time); nullopt if never.
  virtual std::optional<std::string> subjectDeletedAt(const std::string& id) = 0;
};

// What a report is stamped with: the SHA-256 over its exams' canonical content (as the audit
// log digests it: every measurement, the device, the calibration and carriers used) and their
// recordings' SHA-256s as stored, in order. `romscope verify` recomputes it from the store.
std::string reportDataDigest(const std::vector<ExamRecord>& exams);
// The same over the measurements alone (each exam as if its recordings were gone): what still
// holds after `subject delete` removed the subject's personal data and recordings.
std::string reportMeasurementDigest(const std::vector<ExamRecord>& exams);

}  // namespace romscope
