// Tests verify() on each back end: a change made with plain SQL behind the store's back, to a
// row or to the audit log itself, is reported and named.
#include <doctest/doctest.h>

#include "store_fixture.h"

using namespace romscope;

namespace {

struct Filled {
  std::unique_ptr<Store> store;
  std::int64_t exam1 = 0, exam2 = 0;
};

// Two subjects, two exams: audit entries 1–4.
Filled filled(const StoreLocation& location) {
  Filled f{Store::open(location), 0, 0};
  f.store->addSubject(test::subjectNamed("S1"));
  f.store->addSubject(test::subjectNamed("S2"));
  f.exam1 = f.store->saveExam(test::sampleExam("S1", "2026-01-01T10:00:00Z"));
  f.exam2 = f.store->saveExam(test::sampleExam("S2", "2026-01-02T10:00:00Z"));
  return f;
}

bool reports(const VerifyReport& r, const std::string& text) {
  for (const std::string& p : r.problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("verify: an untouched store is ok") {
  test::forEachBackend([&](const StoreLocation& location) {
    Filled f = filled(location);
    const VerifyReport r = f.store->verify();
    CHECK(r.ok);
    CHECK(r.problems.empty());
    CHECK(r.audit_entries == 4);
    CHECK(r.checked_rows == 4);
  });
}

TEST_CASE("verify: a measurement edited with plain SQL is reported, naming the exam") {
  test::forEachBackend([&](const StoreLocation& location) {
    Filled f = filled(location);
    test::rawSql(location, "UPDATE measurements SET rom_deg = rom_deg + 0.5 WHERE exam_id = " +
                               std::to_string(f.exam2) + " AND trial = 2");
    const VerifyReport r = f.store->verify();
    CAPTURE(test::problemsOf(r));
    CHECK_FALSE(r.ok);
    REQUIRE(r.problems.size() == 1);
    CHECK(r.problems[0] == "exam " + std::to_string(f.exam2) +
                               ": its content does not match the audit log (changed outside "
                               "romscope?)");
  });
}

TEST_CASE("verify: other edits behind the store's back") {
  test::forEachBackend([&](const StoreLocation& location) {
    Filled f = filled(location);
    const std::string e1 = std::to_string(f.exam1), e2 = std::to_string(f.exam2);
    SUBCASE("a subject's name") {
      test::rawSql(location, "UPDATE subjects SET name = 'X' WHERE id = 'S2'");
      CHECK(reports(f.store->verify(), "subject \"S2\": its content does not match"));
    }
    SUBCASE("a recording's path") {
      test::rawSql(location, "UPDATE recordings SET path = '/elsewhere' WHERE exam_id = " + e1);
      CHECK(reports(f.store->verify(), "exam " + e1 + ": its content"));
    }
    SUBCASE("a measurement deleted, and the count in its exam row") {
      test::rawSql(location,
                   "DELETE FROM measurements WHERE id = (SELECT max(id) FROM "
                   "measurements WHERE exam_id = " +
                       e1 + ")");
      const VerifyReport r = f.store->verify();
      CHECK(reports(r, "exam " + e1 + ": lists 16 measurements but has 15"));
      CHECK(reports(r, "exam " + e1 + ": its content"));
    }
    SUBCASE("an unknown joint") {
      test::rawSql(location, "UPDATE exams SET joint = 'tail' WHERE id = " + e1);
      CHECK(reports(f.store->verify(), "exam " + e1 + ": unknown joint \"tail\""));
    }
    SUBCASE("an exam added with SQL") {
      test::rawSql(location,
                   "INSERT INTO exams (subject, started_at, joint, side, protocol, "
                   "measurement_count, ended_at, examiner, device_model, device_serial, "
                   "device_firmware, software_version, calibration_sha256, notes, carriers_json, "
                   "calibration_json) VALUES ('S1', 'x', 'knee', 'left', 'unilateral', 0, '', '', "
                   "'', '', '', '', '', '', '', '')");
      CHECK(reports(f.store->verify(), ": not in the audit log (added outside romscope?)"));
    }
    SUBCASE("an exam deleted with SQL") {
      test::rawSql(location, "DELETE FROM measurements WHERE exam_id = " + e2);
      test::rawSql(location, "DELETE FROM recordings WHERE exam_id = " + e2);
      test::rawSql(location, "DELETE FROM exams WHERE id = " + e2);
      CHECK(reports(f.store->verify(), "exam " + e2 + ": in the audit log but not in the store"));
    }
  });
}

TEST_CASE("verify: the audit log edited or cut is reported") {
  test::forEachBackend([&](const StoreLocation& location) {
    Filled f = filled(location);
    bool damaged = false;  // doctest may make a pass that enters no subcase
    SUBCASE("a row in the middle deleted") {
      damaged = true;
      test::rawSql(location, "DELETE FROM audit WHERE seq = 2");
      const VerifyReport r = f.store->verify();
      CAPTURE(test::problemsOf(r));
      CHECK(reports(r, "audit: entry 2 is missing"));
      CHECK(reports(r, "subject \"S2\": not in the audit log"));
      CHECK(r.audit_entries == 3);
    }
    SUBCASE("the last row deleted") {
      damaged = true;
      test::rawSql(location, "DELETE FROM audit WHERE seq = 4");
      CHECK(
          reports(f.store->verify(), "exam " + std::to_string(f.exam2) + ": not in the audit log"));
    }
    SUBCASE("a row's digest edited") {
      damaged = true;
      test::rawSql(location, "UPDATE audit SET digest = 'x' WHERE seq = 3");
      const VerifyReport r = f.store->verify();
      CHECK(reports(r, "audit entry 3: its hash does not match its content"));
      CHECK(reports(r, "exam " + std::to_string(f.exam1) + ": its content does not match"));
    }
    SUBCASE("a row's actor and hash rewritten: its hash and the next link are reported") {
      damaged = true;
      test::rawSql(location, "UPDATE audit SET actor = 'mallory', hash = 'f00d' WHERE seq = 1");
      const VerifyReport r = f.store->verify();
      CHECK(reports(r, "audit entry 1: its hash does not match"));
      CHECK(reports(r, "audit entry 2: its prev_hash is not the hash of the entry before it"));
    }
    SUBCASE("the first rows deleted") {
      damaged = true;
      test::rawSql(location, "DELETE FROM audit WHERE seq <= 2");
      CHECK(reports(f.store->verify(), "audit: entries 1–2 are missing"));
    }
    // writing after the damage keeps the damage visible
    f.store->addSubject(test::subjectNamed("S3"));
    CHECK(f.store->verify().ok == !damaged);
  });
}
