// Store::Access (core/records/store.h): reading never creates a store, never migrates one, and
// reads one it may not write; a PostgreSQL COPY cut short by a bad row leaves the connection
// usable.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include "store_fixture.h"
#include "support/error_of.h"

using namespace romscope;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<StoreError>(f);
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a reader on a missing SQLite store: 'no store at PATH', nothing created") {
  const test::TempDir dir;
  const fs::path missing = dir.path() / "typo" / "romscope.db";
  for (const Store::Access access : {Store::Access::ReadOnly, Store::Access::Existing}) {
    const std::string message = errorOf([&] {
      Store::open({StoreLocation::Kind::Sqlite, missing.string()}, "", access);
    });
    CHECK(contains(message, "no store at " + missing.string()));
    CHECK_FALSE(fs::exists(missing));
    CHECK_FALSE(fs::exists(missing.parent_path()));
  }
  // a writer still creates it
  Store::open({StoreLocation::Kind::Sqlite, missing.string()});
  CHECK(fs::exists(missing));
}

TEST_CASE("a reader on an empty file: no store there, the file untouched") {
  const test::TempDir dir;
  const fs::path empty = dir.path() / "empty.db";
  std::ofstream{empty};
  CHECK(contains(
      errorOf([&] {
        Store::open({StoreLocation::Kind::Sqlite, empty.string()}, "", Store::Access::ReadOnly);
      }),
      "no store at SQLite " + empty.string()));
  CHECK(fs::file_size(empty) == 0);
}

TEST_CASE("a read-only store reads, refuses writes and leaves the file as it was") {
  test::forEachBackend([&](const StoreLocation& location) {
    {
      auto writer = Store::open(location);
      writer->addSubject(test::subjectNamed("R1"));
      writer->saveExam(test::sampleExam("R1", "2026-03-01T10:00:00Z"));
    }
    const bool sqlite = location.kind == StoreLocation::Kind::Sqlite;
    const std::string before = sqlite ? fileBytes(location.path_or_dsn) : "";
    {
      auto reader = Store::open(location, "", Store::Access::ReadOnly);
      CHECK(reader->subjects().size() == 1);
      CHECK(reader->exams(std::nullopt).size() == 1);
      CHECK(reader->verify().ok);
      CHECK_THROWS_AS(reader->addSubject(test::subjectNamed("R2")), StoreError);
    }
    if (sqlite) CHECK(fileBytes(location.path_or_dsn) == before);
    CHECK(Store::open(location)->subjects().size() == 1);  // R2 was not added
  });
}

TEST_CASE("a reader never migrates: an older store is read at its own version") {
  test::forEachBackend([&](const StoreLocation& location) {
    Store::openAtVersion(location, 3)->addSubject(test::subjectNamed("OLD"));
    {
      auto reader = Store::open(location, "", Store::Access::ReadOnly);
      CHECK(reader->schemaVersion() == 3);
      CHECK(reader->subjects().size() == 1);
    }
    auto db = records::connect(location);
    int version = 0;
    db->sql << "SELECT version FROM schema_version", soci::into(version);
    CHECK(version == 3);
  });
}

TEST_CASE("a reader on an empty PostgreSQL schema: no store there, no tables made") {
  const auto location = test::freshPostgres();
  if (!location) return;
  CHECK(contains(errorOf([&] { Store::open(*location, "", Store::Access::ReadOnly); }),
                 "no store at PostgreSQL"));
  auto db = records::connect(*location);
  int tables = -1;
  db->sql << "SELECT count(*) FROM information_schema.tables WHERE table_schema = "
             "current_schema()",
      soci::into(tables);
  CHECK(tables == 0);
}

TEST_CASE("SQLite read-only URIs: immutable only where nothing may write and no WAL is pending") {
  const test::TempDir dir;
  const fs::path db = dir.path() / "s t?.db";
  Store::open({StoreLocation::Kind::Sqlite, db.string()})->addSubject(test::subjectNamed("U"));
  const std::string writable = records::sqliteReadOnlyUri(db.string());
  CHECK(contains(writable, "s%20t%3F.db?mode=ro"));
  CHECK_FALSE(contains(writable, "immutable"));
  if (::geteuid() == 0) {
    MESSAGE(
        "running as root: permission bits do not stop writes; the 0555 folder case is "
        "tested as nobody in tests/app/records_cli_test.cpp");
    return;
  }
  ::chmod(db.c_str(), 0444);
  ::chmod(dir.path().c_str(), 0555);
  CHECK(contains(records::sqliteReadOnlyUri(db.string()), "immutable=1"));
  auto reader =
      Store::open({StoreLocation::Kind::Sqlite, db.string()}, "", Store::Access::ReadOnly);
  CHECK(reader->subjects().size() == 1);
  reader.reset();
  ::chmod(dir.path().c_str(), 0755);
}

TEST_CASE("PostgreSQL: a bad row in the middle of the COPY listing leaves the connection usable") {
  const auto location = test::freshPostgres();
  if (!location) return;
  auto store = Store::open(*location);
  store->addSubject(test::subjectNamed("C1"));
  for (int i = 0; i < 50; ++i)
    store->saveExam(test::sampleExam("C1", "2026-03-01T10:" + std::to_string(10 + i) + ":00Z"));
  test::rawSql(*location,
               "UPDATE exams SET joint = 'tail' WHERE id = (SELECT min(id) + 10 FROM "
               "exams)");
  CHECK(contains(errorOf([&] { store->exams(std::nullopt); }), "unknown joint \"tail\""));
  // the next statements on the same connection work
  CHECK(store->subjects().size() == 1);
  CHECK(store->examCount(std::nullopt) == 50);
}
