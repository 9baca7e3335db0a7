#pragma once
// Issuing a report: drawn, signed (core/sign), written beside its target and renamed into place,
// and its SHA-256 recorded in the store's audit chain before the rename, so that every file
// `romscope verify` may be shown was recorded first. Shared by `romscope report` and the
// visualiser's Report button.
#include <string>

#include "core/records/store.h"
#include "core/sign/signing_key.h"
#include "render/report/exam_report.h"

namespace romscope::report {

// Throws InputError (the file), sign::SigningError or StoreError; the target is untouched then.
IssuedReport issueReport(Store& store, ReportInput input, const sign::SigningKey& key,
                         const std::string& pdf_path);

}  // namespace romscope::report
