// romscope verify FILE.pdf: each thing a report's holder may ask, said separately — is the file
// signed, by which certificate, and untouched since; did this store issue it; do the data behind
// it still hold. Exit 0 only when all do (docs/signed-reports.md).
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/commands.h"
#include "core/io/input_error.h"
#include "core/io/sha256.h"
#include "core/records/store.h"
#include "core/sign/pdf_signature.h"
#include "core/sign/store_key.h"
#include "render/report/exam_report.h"

namespace romscope::app {
namespace {

std::string readPdf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot be read");
  std::stringstream ss;
  ss << file.rdbuf();
  std::string bytes = ss.str();
  if (bytes.rfind("%PDF-", 0) != 0) throw InputError(path, "is not a PDF");
  return bytes;
}

std::string idList(const std::vector<std::int64_t>& ids) {
  std::string out;
  for (const std::int64_t id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return out;
}

// The signature's own check, as pdfsig would make it, and whether the file grew after it.
bool signatureHolds(const std::vector<sign::PdfSignature>& signatures, long long size) {
  if (signatures.empty()) {
    std::printf("signature: NONE (the file carries no PDF digital signature)\n");
    return false;
  }
  const sign::PdfSignature& s = signatures.front();  // the issued revision's
  if (!s.digest_valid) {
    std::printf("signature: NOT VALID (%s)\n", s.problem.c_str());
    return false;
  }
  std::printf("signature: valid (%s, SHA-256), signed %s by %s\n", s.sub_filter.c_str(),
              s.signed_at.c_str(), s.signer_subject.c_str());
  if (signatures.size() > 1 || !s.whole_file) {
    std::printf(
        "ALTERED AFTER SIGNING: the signature covers bytes 0–%lld of %lld; %lld bytes "
        "(another revision) were appended after it\n",
        s.signed_end, size, size - s.signed_end);
    return false;
  }
  std::printf("signed range: the whole file (%lld bytes)\n", size);
  return true;
}

bool certificateKnown(const sign::PdfSignature& s, const sign::SigningKey* store_key,
                      const std::optional<IssuedReport>& issued) {
  const std::string& fp = s.signer_fingerprint;
  if (store_key && fp == store_key->fingerprint()) {
    std::printf("certificate: this store's own key (SHA-256 %s)\n", fp.c_str());
    return true;
  }
  if (issued && fp == issued->signer_sha256) {
    std::printf("certificate: the key this store issued the report with (SHA-256 %s)\n",
                fp.c_str());
    return true;
  }
  std::printf("certificate: ANOTHER key, not this store's (%s, SHA-256 %s)\n",
              s.signer_subject.c_str(), fp.c_str());
  return false;
}

bool recordingMatches(const RecordingRef& r) {
  std::string actual;
  try {
    actual = sha256File(r.path);
  } catch (const std::exception& e) {
    std::printf("recording %s: cannot be read (%s)\n", r.path.c_str(), e.what());
    return false;
  }
  const bool same = actual == r.sha256;
  std::printf("recording %s: %s\n", r.path.c_str(),
              same ? "matches" : ("CHANGED (SHA-256 now " + actual + ")").c_str());
  return same;
}

// The exams behind the stamp against the store: the data digest, else — for a subject whose
// personal data were deleted since — the measurements alone.
bool dataHolds(Store& store, const report::ReportStamp& stamp) {
  bool ok = true;
  std::vector<ExamRecord> exams;
  for (const std::int64_t id : stamp.exam_ids) {
    const auto exam = store.exam(id);
    if (!exam) {
      std::printf("exam %lld: not in %s\n", static_cast<long long>(id),
                  store.description().c_str());
      ok = false;
      continue;
    }
    for (const RecordingRef& r : exam->recordings) ok = recordingMatches(r) && ok;
    exams.push_back(*exam);
  }
  if (exams.size() != stamp.exam_ids.size()) return false;
  if (reportDataDigest(exams) == stamp.data_sha256) {
    std::printf("exam data: matches the report\n");
    return ok;
  }
  const auto deleted = store.subjectDeletedAt(exams.front().subject);
  if (deleted && !stamp.measurement_sha256.empty() &&
      reportMeasurementDigest(exams) == stamp.measurement_sha256) {
    std::printf("exam data: personal data deleted on %s; measurements unchanged\n",
                deleted->c_str());
    return ok;
  }
  std::printf("exam data: CHANGED since the report was made%s\n",
              deleted ? " (the subject's personal data were deleted, and this report predates "
                        "the digest that tells the measurements apart)"
                      : "");
  return false;
}

int verifyCommand(const VerifyOptions& o) {
  const std::string pdf = readPdf(o.pdf);
  const auto stamp = report::findStamp(pdf);
  if (!stamp)
    throw InputError(o.pdf, "has no romscope report stamp (not written by romscope report)");
  const StoreLocation location = resolveStoreLocation(o.db);
  auto store = Store::open(location, "", Store::Access::ReadOnly);
  const auto signatures = sign::findPdfSignatures(pdf);
  const long long size = static_cast<long long>(pdf.size());
  bool ok = signatureHolds(signatures, size);

  const std::string file_sha = sha256Hex(pdf);
  const auto issued = store->issuedReport(file_sha);
  if (!signatures.empty() && signatures.front().digest_valid) {
    const auto store_key = sign::SigningKey::existingStoreKey(sign::storeKeyPath(location));
    ok = certificateKnown(signatures.front(), store_key.get(), issued) && ok;
  }
  if (issued)
    std::printf("file: issued by this store on %s for exam %s (SHA-256 %s)\n",
                issued->issued_at.c_str(), idList(issued->exam_ids).c_str(), file_sha.c_str());
  else
    std::printf(
        "file: NOT issued by this store (SHA-256 %s is not among its %zu issued "
        "reports)\n",
        file_sha.c_str(), store->issuedReportCount());
  ok = issued.has_value() && ok;

  ok = dataHolds(*store, *stamp) && ok;
  const VerifyReport audit = store->verify();
  if (!audit.problems.empty()) {
    std::printf("store: %zu integrity problem(s), first: %s\n", audit.problems.size(),
                audit.problems.front().c_str());
    ok = false;
  }
  std::printf("%s: %s\n", o.pdf.c_str(), ok ? "VERIFIED" : "DOES NOT MATCH");
  return ok ? kExitOk : kExitData;
}

}  // namespace

int runVerify(const VerifyOptions& o) {
  return verifyCommand(o);  // main runs it through the guard
}

}  // namespace romscope::app
