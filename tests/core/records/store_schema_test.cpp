// Tests core/records/schema.cpp: a version 1 store migrated forward, a newer one refused
// untouched, a database that is not a store.
#include <fstream>
#include <iterator>

#include <doctest/doctest.h>

#include "store_fixture.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<StoreError>(f);
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int rawVersion(const StoreLocation& location) {
  auto db = records::connect(location);
  int v = 0;
  db->sql << "SELECT version FROM schema_version", soci::into(v);
  return v;
}

}  // namespace

TEST_CASE("a version 1 store is migrated to the current version on open, data and audit intact") {
  test::forEachBackend([&](const StoreLocation& location) {
    std::int64_t first = 0, second = 0;
    {
      auto v1 = Store::openAtVersion(location, 1);
      CHECK(v1->schemaVersion() == 1);
      SubjectRecord s = test::subjectNamed("OLD1");
      s.name = "Old Timer";
      v1->addSubject(s);
      first = v1->saveExam(test::sampleExam("OLD1", "2025-01-01T10:00:00Z"));
      second = v1->saveExam(test::sampleExam("OLD1", "2025-02-01T10:00:00Z"));
      const auto back = v1->exam(first);
      REQUIRE(back);
      CHECK(back->recordings.empty());  // version 1 keeps none
      CHECK(back->measurements.at(0).frames == 0);
      CHECK(v1->verify().ok);
    }
    CHECK(rawVersion(location) == 1);
    // a change behind the store's back before the migration must still be found after it
    test::rawSql(location,
                 "UPDATE measurements SET rom_deg = 1 WHERE id = (SELECT min(id) FROM "
                 "measurements WHERE exam_id = " +
                     std::to_string(second) + ")");

    auto store = Store::open(location);
    CHECK(store->schemaVersion() == Store::kSchemaVersion);
    CHECK(rawVersion(location) == Store::kSchemaVersion);
    CHECK(store->subject("OLD1")->name == "Old Timer");
    const auto exam = store->exam(first);
    REQUIRE(exam);
    CHECK(exam->measurements.size() == 16);
    CHECK(exam->measurements.at(5).rom_deg == test::sampleExam("", "").measurements.at(5).rom_deg);
    CHECK(exam->measurements.at(0).started_at.empty());  // the version 2 defaults
    CHECK(exam->measurements.at(0).valid_fraction == 0);
    const VerifyReport r = store->verify();
    REQUIRE(r.problems.size() == 1);
    CHECK(r.problems[0].find("exam " + std::to_string(second) + ":") == 0);

    // and it now keeps what version 2 added
    const auto third = store->saveExam(test::sampleExam("OLD1", "2025-03-01T10:00:00Z"));
    CHECK(store->exam(third)->recordings.size() == 1);
    CHECK(store->exam(third)->measurements.at(0).frames == 1200);
    auto reopened = Store::open(location);  // already current: nothing to do
    CHECK(reopened->schemaVersion() == Store::kSchemaVersion);
    CHECK(reopened->verify().problems.size() == 1);
  });
}

TEST_CASE("a store of a newer schema is refused and left unchanged") {
  test::forEachBackend([&](const StoreLocation& location) {
    {
      auto store = Store::open(location);
      store->addSubject(test::subjectNamed("S1"));
    }
    test::rawSql(location, "UPDATE schema_version SET version = 99");
    const bool sqlite = location.kind == StoreLocation::Kind::Sqlite;
    const std::string before = sqlite ? fileBytes(location.path_or_dsn) : "";
    const std::string message = errorOf([&] { Store::open(location); });
    CHECK(message.find("was written by a newer romscope (schema 99, this one reads up to " +
                       std::to_string(Store::kSchemaVersion) + ")") != std::string::npos);
    CHECK(message.rfind(sqlite ? "SQLite " : "PostgreSQL ", 0) == 0);
    CHECK(errorOf([&] { Store::openAtVersion(location, 1); }).find("schema 99") !=
          std::string::npos);
    CHECK(rawVersion(location) == 99);
    CHECK(test::rawCount(location, "audit") == 1);
    if (sqlite) CHECK(fileBytes(location.path_or_dsn) == before);
    // asking for an older version than a store has is refused the same way
    test::rawSql(location, "UPDATE schema_version SET version = 2");
    CHECK(errorOf([&] { Store::openAtVersion(location, 1); }).find("is at schema 2") !=
          std::string::npos);
    CHECK(errorOf([&] {
            Store::openAtVersion(location, Store::kSchemaVersion + 1);
          }).find("no schema version " + std::to_string(Store::kSchemaVersion + 1)) !=
          std::string::npos);
  });
}

TEST_CASE("a database with other tables, or a file that is not one, is not taken over") {
  test::forEachBackend([&](const StoreLocation& location) {
    test::rawSql(location, "CREATE TABLE recordings (x INTEGER)");  // dropped by the fixture
    CHECK(errorOf([&] { Store::open(location); }).find("is not a romscope store") !=
          std::string::npos);
    if (location.kind != StoreLocation::Kind::Sqlite) return;
    const test::TempDir dir;
    const std::string text = (dir.path() / "notes.txt").string();
    std::ofstream(text) << std::string(4096, 'n');
    const std::string message = errorOf([&] { Store::open({StoreLocation::Kind::Sqlite, text}); });
    CHECK(message.find("SQLite " + text) == 0);
    CHECK(message.find("not a database") != std::string::npos);
  });
}
