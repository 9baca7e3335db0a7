#pragma once
// The check behind Store::verify().
#include "core/records/sql.h"

namespace romscope::records {

// The database's own integrity check (SQLite), the audit chain, and each subject's and exam's
// digest against its latest audit entry, in one read transaction. SOCI errors pass through.
VerifyReport verifyStore(Db& db);

}  // namespace romscope::records
