#pragma once
// Issued reports to rows and back (schema version 5), and the audit log's answer to when a
// subject's personal data were deleted. The callers hold the transaction.
#include <optional>
#include <string>
#include <vector>

#include "core/records/sql.h"

namespace romscope::records {

void insertIssuedReport(Db& db, const IssuedReport& report);
std::optional<IssuedReport> loadIssuedReport(Db& db, const std::string& pdf_sha256);
std::vector<IssuedReport> loadIssuedReports(Db& db);  // all, for verify()
std::size_t countIssuedReports(Db& db);
// The canonical content's digest, as the audit entry "report.issue" keeps it.
std::string issuedReportDigest(const IssuedReport& report);
std::optional<std::string> subjectDeletedAt(Db& db, const std::string& subject_id);

}  // namespace romscope::records
