#pragma once
// The schema and its migrations (an ordered list; schema_version holds the last one applied).
#include <string>

#include "core/records/sql.h"

namespace romscope::records {

// The version of the store: 0 for an empty database (or PostgreSQL schema). Throws StoreError for
// one that holds other tables but not romscope's.
int readSchemaVersion(Db& db);

// Throws StoreError when a store at `version` cannot be opened at `target` (≤ kSchemaVersion):
// "… was written by a newer romscope (schema 3, this one reads up to 2)".
void refuseNewer(const Db& db, int version, int target);

// Applies the migrations past the store's version up to `target`, in one write transaction (the
// version is read again under the write lock: two romscopes opening a new store do it once).
// Throws StoreError, with nothing changed, for a store newer than this romscope.
void migrate(Db& db, int target, const std::string& actor);

}  // namespace romscope::records
