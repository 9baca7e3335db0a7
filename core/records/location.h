#pragma once
// A store location taken apart: the PostgreSQL address validated into its parts, the libpq
// connection string made from them, and the description that messages use (never the password).
#include <string>
#include <utility>
#include <vector>

#include "core/records/store.h"

namespace romscope::records {

struct PostgresAddress {
  std::string user, password, host, dbname;
  int port = 5432;
  std::vector<std::pair<std::string, std::string>> options;  // ?sslmode=require&…
};

// postgresql://USER[:PASSWORD]@HOST[:PORT]/DBNAME[?key=value&…] (also postgres://); throws
// StoreError saying what is wrong, with the password blanked out.
PostgresAddress parsePostgresAddress(const std::string& dsn);
// "host='…' port='…' …": libpq's key/value form, every value quoted.
std::string libpqConnectString(const PostgresAddress& address);
// "SQLite /path/romscope.db", "PostgreSQL user@host:5432/db".
std::string describeLocation(const StoreLocation& location);

}  // namespace romscope::records
