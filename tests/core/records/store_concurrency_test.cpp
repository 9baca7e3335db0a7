// Tests the store's reliability: two processes writing at once, a writer killed mid-save, and
// the SQLite file's permissions.
#include <chrono>
#include <random>
#include <signal.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <doctest/doctest.h>

#include "store_fixture.h"

using namespace romscope;

namespace {

constexpr int kPerWriter = 50;

// Opens a Store of its own (the first one in creates the schema), adds a subject and saves
// kPerWriter exams of it.
bool writeExams(const StoreLocation& location, const std::string& subject) {
  auto store = Store::open(location, "writer " + subject);
  store->addSubject(test::subjectNamed(subject));
  for (int i = 0; i < kPerWriter; ++i)
    store->saveExam(test::sampleExam(
        subject, "2026-07-01T10:00:" + std::string(i < 10 ? "0" : "") + std::to_string(i) + "Z",
        1));
  return true;
}

unsigned modeOf(const std::filesystem::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

}  // namespace

TEST_CASE("two processes creating a store and saving at once: both succeed, the chain is whole") {
  test::forEachBackend([&](const StoreLocation& location) {
    const pid_t a = test::startChild([&] { return writeExams(location, "A"); });
    const pid_t b = test::startChild([&] { return writeExams(location, "B"); });
    CHECK(test::waitChild(a) == 0);
    CHECK(test::waitChild(b) == 0);
    auto store = Store::open(location);
    CHECK(store->exams(std::string("A")).size() == kPerWriter);
    CHECK(store->exams(std::string("B")).size() == kPerWriter);
    const VerifyReport r = store->verify();
    CHECK(r.ok);
    CHECK(r.audit_entries == 2 + 2 * kPerWriter);
  });
}

TEST_CASE("a writer killed mid-save leaves only whole exams and a store that verifies") {
  test::TempDir dir;
  const StoreLocation location{StoreLocation::Kind::Sqlite, (dir.path() / "k.db").string()};
  Store::open(location)->addSubject(test::subjectNamed("K"));
  std::mt19937 rng(std::random_device{}());
  const ExamRecord exam = test::sampleExam("K", "2026-07-01T10:00:00Z");
  for (int round = 0; round < 3; ++round) {
    int ready[2];
    REQUIRE(::pipe(ready) == 0);
    const pid_t child = test::startChild([&] {
      auto store = Store::open(location);
      const char byte = 1;
      for (;;) {  // one byte after each save: the parent counts the saves
        store->saveExam(exam);
        if (::write(ready[1], &byte, 1) != 1) return false;
      }
    });
    ::close(ready[1]);
    // the kill lands in the save after a random count of them (1–5): mid-stream, not by a timer
    const int saves = 1 + static_cast<int>(rng() % 5);
    char byte = 0;
    for (int n = 0; n < saves; ++n) REQUIRE(::read(ready[0], &byte, 1) == 1);
    ::kill(child, SIGKILL);
    ::close(ready[0]);  // after the kill: a child writing to a closed pipe would die of SIGPIPE
    CHECK(test::waitChild(child) == -1);
  }
  auto store = Store::open(location);
  const auto exams = store->exams(std::string("K"));
  CHECK(exams.size() >= 3);
  for (const ExamSummary& s : exams) {
    CAPTURE(s.id);
    const auto e = store->exam(s.id);
    REQUIRE(e);
    CHECK(e->measurements.size() == exam.measurements.size());
    CHECK(e->recordings.size() == 1);
  }
  const VerifyReport r = store->verify();
  CHECK(r.ok);
  CHECK(r.audit_entries == 1 + static_cast<long>(exams.size()));
}

TEST_CASE("the SQLite file, its journal and a folder it makes are the user's alone") {
  test::TempDir dir;
  const auto folder = dir.path() / "new" / "romscope";
  const auto path = folder / "romscope.db";
  const auto old_mask = ::umask(022);  // a common umask, that would leave them world-readable
  {
    auto store = Store::open({StoreLocation::Kind::Sqlite, path.string()});
    store->addSubject(test::subjectNamed("S1"));
    CHECK(store->description() == "SQLite " + path.string());
    CHECK(modeOf(path) == 0600);
    CHECK(modeOf(path.string() + "-wal") == 0600);  // open while the store is
    CHECK(modeOf(path.string() + "-shm") == 0600);
  }
  ::umask(old_mask);
  CHECK(modeOf(folder) == 0700);
  CHECK(modeOf(dir.path() / "new") == 0700);
  // a path with a space in it is fine too
  const auto spaced = dir.path() / "my records" / "r o m.db";
  Store::open({StoreLocation::Kind::Sqlite, spaced.string()})->addSubject(test::subjectNamed("S1"));
  CHECK(std::filesystem::exists(spaced));
}
