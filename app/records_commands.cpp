// romscope subject / exam / history / db: the subject/exam store from the command line
// (core/records). Bad input (an unknown subject or exam, a malformed DSN, a store written by a
// newer romscope) gets a message and exit 1 with nothing written.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "app/exam_text.h"
#include "core/exam/exam_json.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/io/utc_time.h"
#include "core/records/store.h"
#include "core/sign/signing_key.h"
#include "core/sign/store_key.h"
#include "render/report/history_plot.h"

namespace romscope::app {
namespace {

// Readers open the store read-only: a missing one is "no store at PATH", never created.
std::unique_ptr<Store> openStore(const std::string& db, Store::Access access) {
  return Store::open(resolveStoreLocation(db), "", access);
}

// Writes text to standard output or, whole or not at all, to a file (never the store itself);
// throws InputError when the file cannot be written.
void writeOut(const std::string& text, const std::string& path, const std::string& db = "") {
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  const StoreLocation store = resolveStoreLocation(db);
  if (store.kind == StoreLocation::Kind::Sqlite)
    refuseOverwritingInput(path, {{store.path_or_dsn, "the store"}});
  writeFileAtomically(path, text);
}

int currentYear() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  return tm.tm_year + 1900;
}

int subjectCommand(const SubjectOptions& o) {
  auto store = openStore(o.db, o.action == "add"    ? Store::Access::Create
                               : o.action == "list" ? Store::Access::ReadOnly
                                                    : Store::Access::Existing);
  if (o.action == "add") {
    SubjectRecord s;
    s.id = o.id;
    s.name = o.name;
    if (o.sex) {
      if (*o.sex != "F" && *o.sex != "M" && *o.sex != "f" && *o.sex != "m")
        throw UsageError("--sex is F or M (got \"" + *o.sex + "\")");
      s.sex = static_cast<char>(std::toupper(static_cast<unsigned char>((*o.sex)[0])));
    }
    if (o.birth_year && (*o.birth_year < 1880 || *o.birth_year > currentYear()))
      throw UsageError("--birth-year " + std::to_string(*o.birth_year) +
                       " is not between 1880 and " + std::to_string(currentYear()));
    s.birth_year = o.birth_year;
    s.notes = o.notes;
    s.created_at = utcNowIso8601();
    store->addSubject(s);
    std::fprintf(stderr, "romscope subject: added %s to %s\n", s.id.c_str(),
                 store->description().c_str());
    return kExitOk;
  }
  if (o.action == "list") {
    const auto subjects = store->subjects();
    writeOut(o.json ? subjectListJson(subjects) : subjectListText(subjects), "-");
    return kExitOk;
  }
  // delete
  if (!store->subject(o.id))
    throw StoreError("no subject \"" + o.id + "\" in " + store->description());
  store->removeSubject(o.id);
  std::fprintf(stderr,
               "romscope subject: %s: name, sex, birth year, notes and recordings removed; the "
               "pseudonymous ID, its exams and the audit entry remain\n",
               o.id.c_str());
  return kExitOk;
}

int examCommand(const ExamOptions& o) {
  if (o.action == "export" && o.json == o.csv)
    throw UsageError("exam export: give --json or --csv");
  auto store = openStore(o.db, Store::Access::ReadOnly);
  if (o.action == "list") {
    if (o.subject && !store->subject(*o.subject))
      throw StoreError("no subject \"" + *o.subject + "\" in " + store->description());
    constexpr std::size_t kTableDefault = 100;  // a screenful or two; the rest on request
    const std::optional<std::size_t> limit = o.all     ? std::nullopt
                                             : o.limit ? o.limit
                                             : o.json  ? std::nullopt
                                                       : std::optional(kTableDefault);
    const auto exams = store->exams(ExamQuery{o.subject, limit});
    writeOut(o.json ? examListJson(exams) : examListText(exams), "-");
    if (limit && exams.size() == *limit) {
      const std::size_t total = store->examCount(o.subject);
      if (total > exams.size())
        std::fprintf(stderr, "romscope exam: the latest %zu of %zu exams (--limit N, --all)\n",
                     exams.size(), total);
    }
    return kExitOk;
  }
  const auto exam = store->exam(o.id);
  if (!exam)
    throw StoreError("no exam " + std::to_string(o.id) + " in " + store->description() +
                     " (romscope exam list shows them)");
  if (o.action == "show") {
    writeOut(o.json ? examToJson(*exam) : examText(*exam), o.output, o.db);
    return kExitOk;
  }
  // export
  writeOut(o.json ? examToJson(*exam, 2, true) : examToCsv(*exam), o.output, o.db);
  return kExitOk;
}

int historyCommand(const HistoryOptions& o) {
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint) throw UsageError("--joint: unknown joint \"" + o.joint + "\"");
  if (!side) throw UsageError("--side is left or right (got \"" + o.side + "\")");
  const StoreLocation location = resolveStoreLocation(o.db);
  if (!o.plot.empty() && location.kind == StoreLocation::Kind::Sqlite)
    refuseOverwritingInput(o.plot, {{location.path_or_dsn, "the store"}});
  auto store = openStore(o.db, Store::Access::ReadOnly);
  if (!store->subject(o.subject))
    throw StoreError("no subject \"" + o.subject + "\" in " + store->description());
  const auto points = store->history(o.subject, *joint, *side);
  writeOut(o.json ? historyJson(o.subject, *joint, *side, points)
                  : historyText(o.subject, *joint, *side, points),
           "-");
  if (!o.plot.empty()) {
    AtomicOutputFile png(o.plot);  // cairo writes the temporary by its path; renamed when whole
    report::writeHistoryPlot(png.tempPath().string(), o.subject, jointPreset(*joint, *side),
                             points);
    png.commit();
    std::fprintf(stderr, "romscope history: plot written to %s\n", o.plot.c_str());
  }
  return kExitOk;
}

// The store's own report-signing key and how many reports it issued (docs/signed-reports.md).
void printSigningKey(Store& store, const StoreLocation& location) {
  const std::string path = sign::storeKeyPath(location);
  std::printf("%zu issued reports\n", store.issuedReportCount());
  if (const auto key = sign::SigningKey::existingStoreKey(path))
    std::printf("signing key %s\n  certificate %s\n  SHA-256 %s\n", path.c_str(),
                key->subject().c_str(), key->fingerprint().c_str());
  else
    std::printf("signing key %s: not made yet (the first `romscope report` makes it)\n",
                path.c_str());
}

int dbCommand(const DbOptions& o) {
  auto store = openStore(o.db, Store::Access::ReadOnly);
  if (o.action == "info") {
    std::printf("%s\nschema version %d\n%zu subjects, %zu exams\n", store->description().c_str(),
                store->schemaVersion(), store->subjects().size(), store->examCount(std::nullopt));
    printSigningKey(*store, resolveStoreLocation(o.db));
    return kExitOk;
  }
  const VerifyReport r = store->verify();
  for (const auto& p : r.problems) std::printf("problem: %s\n", p.c_str());
  std::printf("%s: schema %d, %ld audit entries, %ld rows checked: %s\n",
              store->description().c_str(), store->schemaVersion(), r.audit_entries, r.checked_rows,
              r.ok ? "OK" : "FAILED");
  return r.ok ? kExitOk : kExitData;
}

}  // namespace

int runSubject(const SubjectOptions& o) {
  return subjectCommand(o);  // main runs it through the guard
}
int runExam(const ExamOptions& o) {
  return examCommand(o);  // main runs it through the guard
}
int runHistory(const HistoryOptions& o) {
  return historyCommand(o);  // main runs it through the guard
}
int runDb(const DbOptions& o) {
  return dbCommand(o);  // main runs it through the guard
}

}  // namespace romscope::app
