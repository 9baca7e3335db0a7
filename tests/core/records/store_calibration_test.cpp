// Tests schema version 4 on each back end: a bilateral exam keeps each side's calibration, the
// other side's is covered by the audit digest, and an older store migrates without touching the
// digests of exams that have none.
#include <doctest/doctest.h>

#include "store_fixture.h"

using namespace romscope;

namespace {

ExamRecord twoCalibrations(const std::string& subject, const std::string& started_at) {
  ExamRecord e = test::sampleExam(subject, started_at);  // bilateral, injured left
  e.other_side_calibration =
      calibrationUsed("{\"format\": \"romscope-calibration\", \"side\": \"right\"}\n");
  return e;
}

}  // namespace

TEST_CASE("a bilateral exam keeps each side's calibration") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const ExamRecord saved = twoCalibrations("S1", "2026-12-20T10:00:00Z");
    const std::int64_t id = store->saveExam(saved);
    const auto back = store->exam(id);
    REQUIRE(back);
    CHECK(back->calibration == saved.calibration);
    CHECK(back->other_side_calibration == saved.other_side_calibration);
    CHECK(calibrationOf(*back, Side::Left) == saved.calibration);
    CHECK(calibrationOf(*back, Side::Right) == saved.other_side_calibration);
    CHECK(back->other_side_calibration.sha256.size() == 64);

    // an update replaces it; an exam without one reads back without one
    ExamRecord changed = *back;
    changed.other_side_calibration = {};
    store->updateExam(changed);
    CHECK(store->exam(id)->other_side_calibration.empty());
    const std::int64_t plain = store->saveExam(test::sampleExam("S1", "2026-12-20T11:00:00Z"));
    CHECK(store->exam(plain)->other_side_calibration.empty());
    CHECK(store->verify().ok);
  });
}

TEST_CASE("the other side's calibration edited behind the store's back is found by verify") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const std::int64_t id = store->saveExam(twoCalibrations("S1", "2026-12-20T10:00:00Z"));
    REQUIRE(store->verify().ok);
    SUBCASE("its content") {
      test::rawSql(location, "UPDATE exams SET other_side_calibration_json = '{}'");
    }
    SUBCASE("removed") {
      test::rawSql(location,
                   "UPDATE exams SET other_side_calibration_json = '', "
                   "other_side_calibration_sha256 = ''");
    }
    const VerifyReport r = store->verify();
    CAPTURE(test::problemsOf(r));
    CHECK_FALSE(r.ok);
    REQUIRE(r.problems.size() == 1);
    CHECK(r.problems[0].find("exam " + std::to_string(id) + ": its content does not match") == 0);
  });
}

TEST_CASE("a version 3 store gains per-side calibrations; its exams keep their digests") {
  test::forEachBackend([&](const StoreLocation& location) {
    std::int64_t old_id = 0;
    {
      auto v3 = Store::openAtVersion(location, 3);
      v3->addSubject(test::subjectNamed("S1"));
      // a version 3 store has nowhere to keep the other side's calibration
      old_id = v3->saveExam(twoCalibrations("S1", "2025-01-01T10:00:00Z"));
      CHECK(v3->exam(old_id)->other_side_calibration.empty());
      CHECK(v3->verify().ok);
    }
    const long audit_before = test::rawCount(location, "audit");
    auto store = Store::open(location);
    CHECK(store->schemaVersion() == Store::kSchemaVersion);
    CHECK(test::rawCount(location, "audit") == audit_before);  // nothing to re-digest
    CHECK(store->verify().ok);
    const auto old = store->exam(old_id);
    CHECK(old->other_side_calibration.empty());
    CHECK_FALSE(old->calibration.empty());
    const std::int64_t id = store->saveExam(twoCalibrations("S1", "2026-12-20T10:00:00Z"));
    CHECK_FALSE(store->exam(id)->other_side_calibration.empty());
    CHECK(store->verify().ok);
  });
}
