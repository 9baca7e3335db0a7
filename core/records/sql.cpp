#include "core/records/sql.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <soci/postgresql/soci-postgresql.h>
#include <soci/sqlite3/soci-sqlite3.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "core/records/location.h"

namespace romscope::records {
namespace {

// Any constant: writers to one PostgreSQL database (all its schemas) take turns on it.
constexpr const char* kPostgresWriteLock = "SELECT pg_advisory_xact_lock(7262151120)";

std::string errnoText() {
  return std::strerror(errno);
}

// mkdir -p with 0700 for each folder made here (existing ones are left as they are).
void makeFolders(const std::filesystem::path& folder, const std::string& where) {
  std::error_code ec;
  if (folder.empty() || std::filesystem::is_directory(folder, ec)) return;
  makeFolders(folder.parent_path(), where);
  if (::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST)
    throw StoreError(where + ": cannot create the folder " + folder.string() + ": " + errnoText());
}

// %-escapes for the characters an SQLite URI path gives a meaning to.
std::string uriPath(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#' || c == ' ') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

void openSqlite(Db& db, const std::string& path, Store::Access access) {
  // SOCI's connection string quotes with " and has no escape for it
  if (path.find('"') != std::string::npos)
    throw StoreError(db.description + ": the path may not contain a double quote");
  struct stat st {};
  if (access != Store::Access::Create && ::stat(path.c_str(), &st) != 0)
    throw StoreError("no store at " + path +
                     (errno == ENOENT
                          ? std::string(" (nothing was created: check --db or $ROMSCOPE_DB)")
                          : ": " + errnoText()));
  if (access != Store::Access::ReadOnly) {
    makeFolders(std::filesystem::path(path).parent_path(), db.description);
    // created here so that it is the user's alone from the start; SQLite gives its -wal and
    // -shm files the database file's permissions
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) throw StoreError(db.description + ": cannot open the file: " + errnoText());
    ::close(fd);
  }
  const std::string target = access == Store::Access::ReadOnly ? sqliteReadOnlyUri(path) : path;
  db.dialect = Dialect::Sqlite;
  // A store's connection is only ever used by the thread that holds its Store, so SQLite's
  // per-call connection mutex is pure cost (an eighth of listing 100,000 exams). Multi-thread
  // mode drops it; it must be set before SQLite initialises, and is ignored (SQLITE_MISUSE)
  // when something in the process already initialised SQLite.
  static const int multithread = sqlite_api::sqlite3_config(SQLITE_CONFIG_MULTITHREAD);
  (void)multithread;
  guarded(db, "cannot open", [&] {
    db.sql.open(soci::sqlite3, "timeout=10 db=\"" + target + "\"" +
                                   (access == Store::Access::ReadOnly ? " readonly=1" : ""));
    db.sql << "PRAGMA foreign_keys = ON";
    db.sql << "PRAGMA cache_size = -32768";  // 32 MB: the listing indexes of a large store
  });
}

void openPostgres(Db& db, const std::string& dsn, Store::Access access) {
  const PostgresAddress address = parsePostgresAddress(dsn);
  db.dialect = Dialect::Postgresql;
  try {
    db.sql.open(soci::postgresql, libpqConnectString(address));
  } catch (const soci::soci_error& e) {
    std::string message = e.get_error_message();
    if (!address.password.empty())  // libpq does not echo it, but be sure
      for (std::size_t p; (p = message.find(address.password)) != std::string::npos;)
        message.replace(p, address.password.size(), "***");
    throw StoreError(db.description + ": cannot connect: " + message);
  }
  if (access == Store::Access::ReadOnly)  // a reader's transactions cannot write, nor migrate
    guarded(db, "cannot set read-only",
            [&] { db.sql << "SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY"; });
}

}  // namespace

std::unique_ptr<Db> connect(const StoreLocation& location, Store::Access access) {
  auto db = std::make_unique<Db>();
  db->description = describeLocation(location);
  if (location.kind == StoreLocation::Kind::Sqlite)
    openSqlite(*db, location.path_or_dsn, access);
  else
    openPostgres(*db, location.path_or_dsn, access);
  return db;
}

std::string sqliteReadOnlyUri(const std::string& path) {
  const std::filesystem::path file(path);
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  const bool writable = ::access(path.c_str(), W_OK) == 0 && ::access(folder.c_str(), W_OK) == 0;
  std::error_code ec;
  const auto wal_bytes = std::filesystem::file_size(path + "-wal", ec);
  const bool wal_pending = !ec && wal_bytes > 0;  // commits not yet in the file itself
  return "file:" + uriPath(path) + "?mode=ro" + (writable || wal_pending ? "" : "&immutable=1");
}

void setUpSqliteJournal(Db& db) {
  guarded(db, "cannot set up the journal", [&] {
    std::string mode;
    db.sql << "PRAGMA journal_mode", soci::into(mode);  // WAL is kept in the file: once is enough
    // Switching needs the file to itself for a moment, and SQLite does not wait for that while
    // another connection is writing (it could deadlock): retry for as long as the busy timeout.
    for (int attempt = 0; mode != "wal"; ++attempt) {
      try {
        db.sql << "PRAGMA journal_mode = WAL", soci::into(mode);
        break;  // done, even where the file system cannot do WAL: SQLite then keeps its journal
      } catch (const soci::sqlite3_soci_error& e) {
        const bool busy = e.result() == SQLITE_BUSY || e.result() == SQLITE_LOCKED;
        if (!busy || attempt >= 200) throw;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    // FULL: a committed exam survives a power cut too, not only a crash of romscope
    db.sql << "PRAGMA synchronous = FULL";
  });
}

std::string_view serialKey(Dialect d) {
  return d == Dialect::Sqlite ? "INTEGER PRIMARY KEY AUTOINCREMENT"
                              : "BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY";
}

std::string_view bigInt(Dialect d) {
  return d == Dialect::Sqlite ? "INTEGER" : "BIGINT";
}

std::string_view realType(Dialect d) {
  return d == Dialect::Sqlite ? "REAL" : "DOUBLE PRECISION";
}

Transaction::Transaction(Db& db, Kind kind) : db_(db) {
  guarded(db, "cannot start a transaction", [&] {
    if (db.dialect == Dialect::Sqlite) {
      db.sql << (kind == Kind::Write ? "BEGIN IMMEDIATE" : "BEGIN");
    } else if (kind == Kind::Write) {
      db.sql << "BEGIN";
      db.sql << kPostgresWriteLock;
    } else {
      db.sql << "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY";
    }
  });
}

Transaction::~Transaction() {
  if (!open_) return;
  try {
    db_.sql << "ROLLBACK";
  } catch (const soci::soci_error&) {  // the connection is gone: nothing was committed anyway
  }
}

void Transaction::commit() {
  guarded(db_, "cannot commit", [&] { db_.sql << "COMMIT"; });
  open_ = false;
}

}  // namespace romscope::records
