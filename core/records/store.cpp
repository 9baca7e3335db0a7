#include "core/records/store.h"

#include <cmath>
#include <ctime>
#include <pwd.h>
#include <unistd.h>

#include "core/io/sha256.h"
#include "core/io/utc_time.h"
#include "core/records/audit.h"
#include "core/records/report_rows.h"
#include "core/records/rows.h"
#include "core/records/schema.h"
#include "core/records/sql.h"
#include "core/records/verify.h"

namespace romscope {
namespace {

using records::Db;
using records::guarded;
using records::Transaction;

std::string actorName(const std::string& actor) {
  if (!actor.empty()) return actor;
  if (const passwd* pw = getpwuid(geteuid())) return pw->pw_name;
  return "uid " + std::to_string(geteuid());
}

int currentYear() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return tm.tm_year + 1900;
}

void validateSubject(const SubjectRecord& s) {
  const bool id_ok = !s.id.empty() && s.id.size() <= 64 &&
                     s.id.find_first_not_of(
                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                         "0123456789._-") == std::string::npos;
  if (!id_ok)
    throw StoreError("bad subject ID \"" + s.id +
                     "\": 1 to 64 letters, digits, '.', '_' or '-' (a pseudonym, not a name)");
  if (s.sex && *s.sex != 'F' && *s.sex != 'M')
    throw StoreError("subject \"" + s.id + "\": sex must be F or M");
  if (s.birth_year && (*s.birth_year < 1880 || *s.birth_year > currentYear()))
    throw StoreError("subject \"" + s.id + "\": birth year " + std::to_string(*s.birth_year) +
                     " is not between 1880 and " + std::to_string(currentYear()));
}

void validateExam(const ExamRecord& e) {
  for (std::size_t i = 0; i < e.measurements.size(); ++i) {
    const Measurement& m = e.measurements[i];
    const std::string where = "measurement " + std::to_string(i + 1) + " (" + m.direction + ")";
    for (const double v :
         {m.min_deg, m.max_deg, m.rom_deg, m.sd_deg, m.valid_fraction, m.duration_s})
      if (!std::isfinite(v)) throw StoreError(where + " has a value that is not a finite number");
    if (m.muscle && (*m.muscle < 0 || *m.muscle > 5))
      throw StoreError(where + ": muscle grade must be M0 to M5");
  }
}

// One class for both back ends: the SQL differences live in records::Dialect's few functions.
// Not thread-safe: one Store per thread (or process).
class SqlStore final : public Store {
 public:
  SqlStore(std::unique_ptr<Db> db, std::string actor)
      : db_(std::move(db)), actor_(std::move(actor)) {}

  int schemaVersion() override { return db_->version; }
  std::string description() const override { return db_->description; }

  void addSubject(const SubjectRecord& subject) override {
    validateSubject(subject);
    SubjectRecord s = subject;
    if (s.created_at.empty()) s.created_at = utcNowIso8601();
    s.deleted = false;
    guarded(*db_, "cannot add subject \"" + s.id + "\"", [&] {
      Transaction tx(*db_, Transaction::Kind::Write);
      if (!records::loadSubjects(*db_, s.id).empty())
        throw StoreError("subject \"" + s.id + "\" already exists in " + db_->description);
      records::insertSubject(*db_, s);
      records::appendAudit(*db_, actor_, "subject.add", "subject", s.id, records::subjectDigest(s));
      tx.commit();
    });
  }

  std::optional<SubjectRecord> subject(const std::string& id) override {
    if (id.empty()) return std::nullopt;
    const auto found =
        guarded(*db_, "cannot read subjects", [&] { return records::loadSubjects(*db_, id); });
    return found.empty() ? std::nullopt : std::optional(found.front());
  }

  std::vector<SubjectRecord> subjects() override {
    return guarded(*db_, "cannot read subjects", [&] { return records::loadSubjects(*db_); });
  }

  void removeSubject(const std::string& id) override;
  std::int64_t saveExam(const ExamRecord& exam) override;
  void updateExam(const ExamRecord& exam) override;

  std::optional<ExamRecord> exam(std::int64_t id) override {
    auto found = guarded(*db_, "cannot read exam " + std::to_string(id), [&] {
      Transaction tx(*db_, Transaction::Kind::Read);
      auto exams = records::loadExams(*db_, id, id);
      tx.commit();
      return exams;
    });
    if (found.empty()) return std::nullopt;
    if (!found.front().problem.empty())
      throw StoreError(db_->description + ": exam " + std::to_string(id) + " has an " +
                       found.front().problem + " (see romscope verify)");
    return std::move(found.front().record);
  }

  std::vector<ExamSummary> exams(const ExamQuery& query) override {
    return guarded(*db_, "cannot list exams", [&] { return records::listExams(*db_, query); });
  }

  std::size_t examCount(const std::optional<std::string>& subject) override {
    return guarded(*db_, "cannot count exams", [&] { return records::countExams(*db_, subject); });
  }

  std::vector<HistoryPoint> history(const std::string& subject, Joint joint, Side side) override {
    return guarded(*db_, "cannot read the history of \"" + subject + "\"",
                   [&] { return records::loadHistory(*db_, subject, joint, side); });
  }

  VerifyReport verify() override {
    return guarded(*db_, "cannot verify", [&] { return records::verifyStore(*db_); });
  }

  void recordIssuedReport(const IssuedReport& report) override;

  std::optional<IssuedReport> issuedReport(const std::string& pdf_sha256) override {
    return guarded(*db_, "cannot read the issued reports", [&] {
      Transaction tx(*db_, Transaction::Kind::Read);
      auto found = records::loadIssuedReport(*db_, pdf_sha256);
      tx.commit();
      return found;
    });
  }

  std::size_t issuedReportCount() override {
    return guarded(*db_, "cannot count the issued reports",
                   [&] { return records::countIssuedReports(*db_); });
  }

  std::optional<std::string> subjectDeletedAt(const std::string& id) override {
    return guarded(*db_, "cannot read the audit log",
                   [&] { return records::subjectDeletedAt(*db_, id); });
  }

 private:
  // Inside a write transaction: the subject exists and has not been removed.
  void requireLiveSubject(const std::string& id) {
    const auto found = records::loadSubjects(*db_, id);
    if (found.empty())
      throw StoreError("no subject \"" + id + "\" (add it with `romscope subject add " + id + "`)");
    if (found.front().deleted)
      throw StoreError("subject \"" + id + "\" was removed; it takes no new exams");
  }

  std::string examDigest(const ExamRecord& e) { return records::examDigest(e, db_->version); }

  std::unique_ptr<Db> db_;
  std::string actor_;
};

void SqlStore::removeSubject(const std::string& id) {
  guarded(*db_, "cannot remove subject \"" + id + "\"", [&] {
    Transaction tx(*db_, Transaction::Kind::Write);
    const auto found = records::loadSubjects(*db_, id);
    if (found.empty()) throw StoreError("no subject \"" + id + "\" in " + db_->description);
    if (found.front().deleted) return;  // already removed: nothing to do, nothing to log
    const std::vector<std::int64_t> redacted = records::redactSubject(*db_, id);
    records::appendAudit(*db_, actor_, "subject.delete", "subject", id,
                         records::subjectDigest(records::loadSubjects(*db_, id).front()));
    for (const std::int64_t exam : redacted)  // their recordings went: new digests
      for (const auto& x : records::loadExams(*db_, exam, exam))
        records::appendAudit(*db_, actor_, "exam.redact", "exam", std::to_string(exam),
                             examDigest(x.record));
    tx.commit();
  });
}

std::int64_t SqlStore::saveExam(const ExamRecord& exam) {
  validateExam(exam);
  return guarded(*db_, "cannot save the exam", [&] {
    Transaction tx(*db_, Transaction::Kind::Write);
    requireLiveSubject(exam.subject);
    ExamRecord stored = exam;
    if (db_->version < 2) stored.recordings.clear();  // what a version 1 store keeps
    stored.id = records::insertExam(*db_, stored);
    records::appendAudit(*db_, actor_, "exam.save", "exam", std::to_string(stored.id),
                         examDigest(stored));
    tx.commit();
    return stored.id;
  });
}

void SqlStore::updateExam(const ExamRecord& exam) {
  validateExam(exam);
  const std::string id = std::to_string(exam.id);
  guarded(*db_, "cannot update exam " + id, [&] {
    Transaction tx(*db_, Transaction::Kind::Write);
    std::string subject;
    const long long key = exam.id;
    db_->sql << "SELECT subject FROM exams WHERE id = :id", soci::into(subject), soci::use(key);
    if (!db_->sql.got_data()) throw StoreError("no exam " + id + " in " + db_->description);
    if (subject != exam.subject)
      throw StoreError("exam " + id + " is of subject \"" + subject + "\", not \"" + exam.subject +
                       "\"");
    ExamRecord stored = exam;
    if (db_->version < 2) stored.recordings.clear();
    records::replaceExam(*db_, stored);
    records::appendAudit(*db_, actor_, "exam.update", "exam", id, examDigest(stored));
    tx.commit();
  });
}

void SqlStore::recordIssuedReport(const IssuedReport& report) {
  if (db_->version < 5)
    throw StoreError(db_->description + " is at schema " + std::to_string(db_->version) +
                     ": it keeps no issued reports (open it with this romscope to migrate)");
  IssuedReport r = report;
  if (r.issued_at.empty()) r.issued_at = utcNowIso8601();
  r.actor = actor_;
  guarded(*db_, "cannot record the issued report", [&] {
    Transaction tx(*db_, Transaction::Kind::Write);
    records::insertIssuedReport(*db_, r);
    records::appendAudit(*db_, actor_, "report.issue", "report", r.pdf_sha256,
                         records::issuedReportDigest(r));
    tx.commit();
  });
}

std::unique_ptr<Store> openStore(const StoreLocation& location, int target,
                                 const std::string& actor, Store::Access access) {
  std::unique_ptr<Db> db = records::connect(location, access);
  // refused before anything is written: the journal mode is set only for a store we can read
  int version = 0;
  {  // one snapshot for the two catalogue reads: another process may be creating the store now
    records::Transaction tx(*db, records::Transaction::Kind::Read);
    version = records::readSchemaVersion(*db);
    tx.commit();
  }
  records::refuseNewer(*db, version, target);
  if (access != Store::Access::Create && version == 0)
    throw StoreError("no store at " + db->description + " (it holds no romscope tables)");
  if (access == Store::Access::ReadOnly) {
    db->version = version;  // read as it is: a reader never migrates
    return std::make_unique<SqlStore>(std::move(db), actorName(actor));
  }
  if (db->dialect == records::Dialect::Sqlite) records::setUpSqliteJournal(*db);
  if (version < target)
    records::migrate(*db, target, actorName(actor));
  else
    db->version = version;
  return std::make_unique<SqlStore>(std::move(db), actorName(actor));
}

}  // namespace

std::string reportDataDigest(const std::vector<ExamRecord>& exams) {
  std::string text = "romscope report data v1";
  for (const ExamRecord& exam : exams) {
    text += "\nexam " + std::to_string(exam.id) + " " +
            records::examDigest(exam, Store::kSchemaVersion);
    for (const RecordingRef& r : exam.recordings) text += "\nrecording " + r.sha256;
  }
  return sha256Hex(text);
}

std::string reportMeasurementDigest(const std::vector<ExamRecord>& exams) {
  std::string text = "romscope report measurements v1";
  for (ExamRecord exam : exams) {
    exam.recordings.clear();
    text += "\nexam " + std::to_string(exam.id) + " " +
            records::examDigest(exam, Store::kSchemaVersion);
  }
  return sha256Hex(text);
}

std::unique_ptr<Store> Store::open(const StoreLocation& location, const std::string& actor,
                                   Access access) {
  return openStore(location, kSchemaVersion, actor, access);
}

std::unique_ptr<Store> Store::openAtVersion(const StoreLocation& location, int version) {
  if (version < 1 || version > kSchemaVersion)
    throw StoreError("no schema version " + std::to_string(version) + " (1 to " +
                     std::to_string(kSchemaVersion) + ")");
  return openStore(location, version, "", Access::Create);
}

}  // namespace romscope
