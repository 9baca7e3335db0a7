// Schema version 5 on each back end: an issued report is kept by its PDF's SHA-256 with its audit
// entry; verify() catches an edited or an added row; a version 4 store reads as having issued
// none and migrates with nothing to re-digest; when a subject's personal data were deleted.
#include <doctest/doctest.h>

#include "store_fixture.h"

using namespace romscope;

namespace {

IssuedReport issued(const std::string& sha, std::vector<std::int64_t> exams) {
  IssuedReport r;
  r.pdf_sha256 = sha;
  r.issued_at = "2026-12-23T10:00:00Z";
  r.exam_ids = std::move(exams);
  r.data_sha256 = std::string(64, 'd');
  r.signer_sha256 = std::string(64, 'c');
  return r;
}

}  // namespace

TEST_CASE("issued reports: kept, found by their SHA-256, audited") {
  test::forEachBackend([](const StoreLocation& location) {
    auto store = Store::open(location, "dr.li");
    store->addSubject(test::subjectNamed("S1"));
    const std::int64_t exam = store->saveExam(test::sampleExam("S1", "2026-12-23T09:00:00Z"));
    CHECK(store->issuedReportCount() == 0);
    CHECK_FALSE(store->issuedReport(std::string(64, 'a')));
    const long audit_before = test::rawCount(location, "audit");
    store->recordIssuedReport(issued(std::string(64, 'a'), {exam}));
    CHECK(test::rawCount(location, "audit") == audit_before + 1);
    CHECK(store->issuedReportCount() == 1);
    const auto found = store->issuedReport(std::string(64, 'a'));
    REQUIRE(found);
    CHECK(found->exam_ids == std::vector<std::int64_t>{exam});
    CHECK(found->issued_at == "2026-12-23T10:00:00Z");
    CHECK(found->actor == "dr.li");
    CHECK(found->signer_sha256 == std::string(64, 'c'));
    CHECK(store->verify().ok);
    // the same file twice is one issue, refused
    CHECK_THROWS_AS(store->recordIssuedReport(issued(std::string(64, 'a'), {exam})), StoreError);

    SUBCASE("an edited row is found") {
      test::rawSql(location, "UPDATE issued_reports SET exam_ids = '999'");
      const VerifyReport r = store->verify();
      CHECK_FALSE(r.ok);
      CHECK(test::problemsOf(r).find("issued report aaaaaaaaaaaa") != std::string::npos);
    }
    SUBCASE("a row added behind the store's back is found") {
      test::rawSql(location, "INSERT INTO issued_reports VALUES ('" + std::string(64, 'b') +
                                 "', 'x', 'y', '1', 'd', 'c')");
      CHECK(test::problemsOf(store->verify()).find("not in the audit log") != std::string::npos);
    }
    SUBCASE("a row deleted behind the store's back is found") {
      test::rawSql(location, "DELETE FROM issued_reports");
      CHECK(test::problemsOf(store->verify()).find("report " + std::string(64, 'a')) !=
            std::string::npos);
    }
  });
}

TEST_CASE("a version 4 store has issued nothing, and migrates without new audit entries") {
  test::forEachBackend([](const StoreLocation& location) {
    {
      auto v4 = Store::openAtVersion(location, 4);
      v4->addSubject(test::subjectNamed("S1"));
      v4->saveExam(test::sampleExam("S1", "2026-12-01T09:00:00Z"));
      CHECK(v4->issuedReportCount() == 0);
      CHECK_FALSE(v4->issuedReport(std::string(64, 'a')));
      CHECK_THROWS_WITH_AS(v4->recordIssuedReport(issued(std::string(64, 'a'), {1})),
                           doctest::Contains("keeps no issued reports"), StoreError);
    }
    const long audit_before = test::rawCount(location, "audit");
    auto store = Store::open(location);
    CHECK(store->schemaVersion() == 5);
    CHECK(test::rawCount(location, "audit") == audit_before);
    CHECK(store->verify().ok);
  });
}

TEST_CASE("when a subject's personal data were deleted") {
  test::forEachBackend([](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    CHECK_FALSE(store->subjectDeletedAt("S1"));
    store->removeSubject("S1");
    const auto at = store->subjectDeletedAt("S1");
    REQUIRE(at);
    CHECK(at->size() == 20);  // 2026-12-23T10:00:00Z
    CHECK_FALSE(store->subjectDeletedAt("S2"));
  });
}

TEST_CASE("the measurement digest ignores the recordings that a deletion removes") {
  ExamRecord e = test::sampleExam("S1", "2026-12-01T09:00:00Z");
  e.id = 3;
  e.recordings.push_back({"/x.rsrec", std::string(64, 'e'), 100});
  ExamRecord redacted = e;
  redacted.recordings.clear();
  CHECK(reportDataDigest({e}) != reportDataDigest({redacted}));
  CHECK(reportMeasurementDigest({e}) == reportMeasurementDigest({redacted}));
  ExamRecord changed = redacted;
  changed.measurements.front().rom_deg += 1;
  CHECK(reportMeasurementDigest({changed}) != reportMeasurementDigest({redacted}));
}
