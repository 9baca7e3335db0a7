// Tests core/records/store_location.cpp: where the store is, and what a bad address says.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <doctest/doctest.h>

#include "core/records/location.h"
#include "core/records/store.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

std::string errorOf(const std::string& option) {
  return test::errorOf<StoreError>([&] { (void)resolveStoreLocation(option); });
}

// Sets (or unsets, value null) an environment variable for one scope.
class EnvVar {
 public:
  EnvVar(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~EnvVar() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("the default store is $XDG_DATA_HOME/romscope/romscope.db, else ~/.local/share") {
  const EnvVar db("ROMSCOPE_DB", nullptr);
  {
    const EnvVar xdg("XDG_DATA_HOME", "/srv/data");
    const StoreLocation l = resolveStoreLocation("");
    CHECK(l.kind == StoreLocation::Kind::Sqlite);
    CHECK(l.path_or_dsn == "/srv/data/romscope/romscope.db");
  }
  const EnvVar xdg("XDG_DATA_HOME", nullptr);
  const EnvVar home("HOME", "/home/ana");
  CHECK(resolveStoreLocation("").path_or_dsn == "/home/ana/.local/share/romscope/romscope.db");
  const EnvVar relative("XDG_DATA_HOME", "data");  // relative: ignored, as the spec says
  CHECK(resolveStoreLocation("").path_or_dsn == "/home/ana/.local/share/romscope/romscope.db");
}

TEST_CASE("--db overrides $ROMSCOPE_DB, which overrides the default") {
  const EnvVar db("ROMSCOPE_DB", "/var/lib/romscope/clinic.db");
  CHECK(resolveStoreLocation("").path_or_dsn == "/var/lib/romscope/clinic.db");
  CHECK(resolveStoreLocation("/tmp/x.db").path_or_dsn == "/tmp/x.db");
  const StoreLocation pg = resolveStoreLocation("postgresql://rom@db.clinic.local:5433/romscope");
  CHECK(pg.kind == StoreLocation::Kind::Postgresql);
  CHECK(records::describeLocation(pg) == "PostgreSQL rom@db.clinic.local:5433/romscope");
  // a relative path is made absolute, so that messages say where the file is
  const StoreLocation rel = resolveStoreLocation("sub/../r.db");
  CHECK(rel.path_or_dsn == (std::filesystem::current_path() / "r.db").string());
}

TEST_CASE("a PostgreSQL address is taken apart, the password never shown") {
  const auto a = records::parsePostgresAddress(
      "postgresql://rom%40x:s3cr%27t@[::1]:6543/clinic%20db?sslmode=require");
  CHECK(a.user == "rom@x");
  CHECK(a.password == "s3cr't");
  CHECK(a.host == "::1");
  CHECK(a.port == 6543);
  CHECK(a.dbname == "clinic db");
  REQUIRE(a.options.size() == 1);
  CHECK(a.options[0] == std::pair<std::string, std::string>{"sslmode", "require"});
  const std::string conninfo = records::libpqConnectString(a);
  CHECK(conninfo.find("password='s3cr\\'t'") != std::string::npos);
  CHECK(conninfo.find("dbname='clinic db'") != std::string::npos);
  const StoreLocation l = resolveStoreLocation("postgres://rom:hunter2@db/clinic");
  CHECK(records::parsePostgresAddress(l.path_or_dsn).port == 5432);
  CHECK(records::describeLocation(l) == "PostgreSQL rom@db:5432/clinic");
}

TEST_CASE("a malformed address says what is wrong") {
  const std::pair<const char*, const char*> cases[] = {
      {"postgresql://db.local:5432/romscope", "names no user"},
      {"postgresql://@db.local:5432/romscope", "names no user"},
      {"postgresql://rom@:5432/romscope", "names no host"},
      {"postgresql://rom@db.local:0/romscope", "not a number from 1 to 65535"},
      {"postgresql://rom@db.local:65536/romscope", "not a number from 1 to 65535"},
      {"postgresql://rom@db.local:54x2/romscope", "port \"54x2\""},
      {"postgresql://rom@db.local:/romscope", "not a number from 1 to 65535"},
      {"postgresql://rom@db.local:5432", "names no database"},
      {"postgresql://rom@db.local:5432/", "names no database"},
      {"postgresql://rom@db_local:5432/romscope", "bad host name"},
      {"postgresql://rom@db.local:5432/romscope?sslmode", "bad option"},
      {"postgresql://rom@db.local:5432/romscope?password=x", "bad option"},
      {"postgresql://r%zzm@db.local:5432/romscope", "bad %-escape"},
      {"mysql://rom@db.local:3306/romscope", "unknown kind of store \"mysql://\""},
  };
  for (const auto& [dsn, expected] : cases) {
    CAPTURE(dsn);
    const std::string message = errorOf(dsn);
    CHECK(message.find(expected) != std::string::npos);
    if (std::string(dsn).rfind("postgresql", 0) == 0)
      CHECK(message.find("expected postgresql://USER@HOST:PORT/DBNAME") != std::string::npos);
  }
  for (const char* dsn :
       {"postgresql://rom:topsecret@db.local:99999/romscope",
        "postgresql://rom:top/sec?ret@db.local:5432", "postgresql://rom:top@secret@/romscope"}) {
    CAPTURE(dsn);
    const std::string message = errorOf(dsn);
    CHECK(message.find("sec") == std::string::npos);
    CHECK(message.find("rom:***@") != std::string::npos);
  }
  // an unescaped '/' or '@' in the password is still read as the password
  CHECK(records::parsePostgresAddress("postgresql://rom:a/b@c@db:5432/x").password == "a/b@c");
}

TEST_CASE("a server that cannot be reached: the message names it, without the password") {
  std::string message;
  try {
    Store::open(resolveStoreLocation("postgresql://rom:sekret@127.0.0.1:1/romscope"));
  } catch (const StoreError& e) {
    message = e.what();
  }
  CHECK(message.find("PostgreSQL rom@127.0.0.1:1/romscope: cannot connect: ") == 0);
  CHECK(message.find("sekret") == std::string::npos);
}
