#pragma once
// Where a store's own signing key lives: beside an SQLite file (romscope.db →
// romscope.db.signing-key.pem), or for a PostgreSQL store in the user's data folder, one file per
// server and database ($XDG_DATA_HOME/romscope/signing-keys/USER@HOST_PORT_DB.pem).
#include <string>

#include "core/records/store.h"

namespace romscope::sign {

std::string storeKeyPath(const StoreLocation& location);
// The subject of the store's self-signed certificate: "romscope SQLite /path/romscope.db".
std::string storeKeyName(const StoreLocation& location);

}  // namespace romscope::sign
