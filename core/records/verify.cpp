// verify(): the database's own check, the audit chain, and every subject's and exam's content
// against the digest of its latest audit entry, all in one snapshot.
#include "core/records/verify.h"

#include <algorithm>
#include <unordered_set>

#include "core/records/audit.h"
#include "core/records/report_rows.h"
#include "core/records/rows.h"

namespace romscope::records {
namespace {

constexpr int kChunk = 500;  // exams loaded at a time

void problem(VerifyReport& r, std::string text) {
  r.ok = false;
  r.problems.push_back(std::move(text));
}

void integrityCheck(Db& db, VerifyReport& r) {
  // PostgreSQL keeps its own pages consistent (and checks them with checksums where enabled);
  // nothing cheap to ask it here
  if (db.dialect != Dialect::Sqlite) return;
  std::string line;
  soci::statement st = (db.sql.prepare << "PRAGMA integrity_check", soci::into(line));
  st.execute();
  while (st.fetch())
    if (line != "ok") problem(r, "database: " + line);
}

// One entity against its latest audit entry.
void checkDigest(VerifyReport& r, const LatestDigests& latest, const std::string& key,
                 const std::string& name, const std::string& digest) {
  ++r.checked_rows;
  const auto it = latest.find(key);
  if (it == latest.end())
    problem(r, name + ": not in the audit log (added outside romscope?)");
  else if (it->second != digest)
    problem(r, name + ": its content does not match the audit log (changed outside romscope?)");
}

void checkExams(Db& db, VerifyReport& r, const LatestDigests& latest,
                std::unordered_set<std::string>& seen) {
  for (std::int64_t after = 0, last; (last = examIdAfter(db, after, kChunk)) != 0; after = last) {
    for (const LoadedExam& x : loadExams(db, after + 1, last)) {
      const std::string id = std::to_string(x.record.id), name = "exam " + id;
      seen.insert(entityKey("exam", id));
      if (!x.problem.empty()) problem(r, name + ": " + x.problem);
      if (x.stored_measurements != static_cast<int>(x.record.measurements.size()))
        problem(r, name + ": lists " + std::to_string(x.stored_measurements) +
                       " measurements but has " + std::to_string(x.record.measurements.size()));
      checkDigest(r, latest, entityKey("exam", id), name, examDigest(x.record, db.version));
    }
  }
}

}  // namespace

VerifyReport verifyStore(Db& db) {
  VerifyReport r;
  Transaction tx(db, Transaction::Kind::Read);
  integrityCheck(db, r);
  const LatestDigests latest = walkAudit(db, &r);
  std::unordered_set<std::string> seen;
  for (const SubjectRecord& s : loadSubjects(db)) {
    seen.insert(entityKey("subject", s.id));
    checkDigest(r, latest, entityKey("subject", s.id), "subject \"" + s.id + "\"",
                subjectDigest(s));
  }
  checkExams(db, r, latest, seen);
  for (const IssuedReport& issued : loadIssuedReports(db)) {
    seen.insert(entityKey("report", issued.pdf_sha256));
    checkDigest(r, latest, entityKey("report", issued.pdf_sha256),
                "issued report " + issued.pdf_sha256.substr(0, 12), issuedReportDigest(issued));
  }
  std::vector<std::string> gone;  // in the log, not in the tables
  for (const auto& entry : latest)
    if (!seen.count(entry.first)) gone.push_back(entry.first);
  std::sort(gone.begin(), gone.end());
  for (std::string key : gone) {
    key[key.find(':')] = ' ';
    problem(r, key + ": in the audit log but not in the store (deleted outside romscope?)");
  }
  tx.commit();
  return r;
}

}  // namespace romscope::records
