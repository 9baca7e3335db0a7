#pragma once
// What every part of the store works through: a SOCI session, which back end it is (the few SQL
// differences are small functions of that), and the transactions that serialise writers.
#include <memory>
#include <soci/soci.h>
#include <string>
#include <string_view>

#include "core/records/store.h"

namespace romscope::records {

enum class Dialect { Sqlite, Postgresql };

struct Db {
  soci::session sql;
  Dialect dialect = Dialect::Sqlite;
  std::string description;  // "SQLite /path", "PostgreSQL user@host:port/db": no password
  int version = 0;          // the schema version the store reads and writes
};

// Connects. SQLite: creates the folder (0700) and the file (0600) first (Access::Create only;
// otherwise a missing file is "no store at PATH"), turns on foreign keys and a 10 s busy
// timeout; WAL is set by setUpSqliteJournal once the schema version is known to be ours.
// ReadOnly: SQLite through sqliteReadOnlyUri, PostgreSQL with read-only transactions. Throws
// StoreError naming the store.
std::unique_ptr<Db> connect(const StoreLocation& location,
                            Store::Access access = Store::Access::Create);
// How a reader opens an SQLite file: "file:PATH?mode=ro", or with immutable=1 where this process
// may not write the file or its folder (SQLite could not make its -shm there) and no -wal file
// holds commits, so that a store on read-only media or in a 0555 folder still reads.
std::string sqliteReadOnlyUri(const std::string& path);
void setUpSqliteJournal(Db& db);

// DDL column types.
std::string_view serialKey(Dialect d);  // an auto-assigned 64-bit primary key
std::string_view bigInt(Dialect d);
std::string_view realType(Dialect d);

// One transaction; rolls back unless committed. Write takes the store's one write lock first
// (SQLite BEGIN IMMEDIATE, PostgreSQL a transaction-scoped advisory lock), so the audit chain
// is extended by one writer at a time and a second writer waits instead of failing. Read is one
// consistent snapshot.
class Transaction {
 public:
  enum class Kind { Read, Write };
  Transaction(Db& db, Kind kind);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Db& db_;
  bool open_ = true;
};

// Runs f, turning a SOCI error into StoreError("<store>: <what>: <SOCI's message>").
template <class F>
auto guarded(const Db& db, std::string_view what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const soci::soci_error& e) {
    throw StoreError(db.description + ": " + std::string(what) + ": " + e.get_error_message());
  }
}

}  // namespace romscope::records
