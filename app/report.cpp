// romscope report: stored exams as a signed PDF (graded by CN-2016 or against AAOS), its SHA-256
// recorded in the store's audit chain (romscope verify, app/verify.cpp, checks it).
#include <cstdio>
#include <stdexcept>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "app/report_signing.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/joints/language.h"
#include "core/records/store.h"
#include "core/sign/store_key.h"
#include "render/report/exam_report.h"
#include "render/report/report_assembly.h"
#include "render/report/report_issue.h"

namespace romscope::app {
namespace {

int reportCommand(const ReportOptions& o) {
  report::ReportRequest request;
  const auto lang = parseLanguage(o.lang);
  if (!lang) throw UsageError("--lang is en or zh (got \"" + o.lang + "\")");
  request.lang = *lang;
  const auto standard = parseStandard(o.standard);
  if (!standard) throw UsageError("--standard is cn2016 or aaos (got \"" + o.standard + "\")");
  request.standard = *standard;
  request.settings = report::loadReportSettings(o.settings);
  request.software_version = ROMSCOPE_VERSION_STRING;
  for (const long long id : o.exam_ids) request.exam_ids.push_back(id);
  const StoreLocation location = resolveStoreLocation(o.db);
  // a report is recorded in the store it reports from: an existing one, never made here
  std::vector<NamedInput> inputs = {
      {o.sign_key.empty() ? sign::storeKeyPath(location) : o.sign_key, "the signing key"},
      {o.settings, "--settings"}};
  if (location.kind == StoreLocation::Kind::Sqlite)
    inputs.push_back({location.path_or_dsn, "the store"});
  refuseOverwritingInput(o.output, inputs);
  auto store = Store::open(location, "", Store::Access::Existing);
  const sign::SigningKey key = reportSigningKey(o.sign_key, location);
  const report::ReportInput in = report::assembleReport(*store, request);
  for (const report::ReportExam& x : in.exams)
    if (!x.cn2016 && !x.aaos)
      std::fprintf(stderr, "romscope report: exam %lld not graded: %s\n",
                   static_cast<long long>(x.exam.id), x.grade_error.c_str());
  const IssuedReport issued = report::issueReport(*store, in, key, o.output);
  std::fprintf(stderr,
               "romscope report: %zu exam(s) → %s (%s, %s), data SHA-256 %s\n"
               "  signed by %s (certificate SHA-256 %s)\n  file SHA-256 %s, recorded in %s\n",
               in.exams.size(), o.output.c_str(), o.lang.c_str(),
               std::string(standardName(in.standard)).c_str(), in.data_sha256.c_str(),
               key.subject().c_str(), key.fingerprint().c_str(), issued.pdf_sha256.c_str(),
               store->description().c_str());
  return kExitOk;
}

}  // namespace

int runReport(const ReportOptions& o) {
  return reportCommand(o);  // errors end through the one guard (app/command_guard.h)
}

}  // namespace romscope::app
