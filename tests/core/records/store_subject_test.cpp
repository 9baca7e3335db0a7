// Tests the subjects of core/records on each back end: add, list, get, remove, and what is
// refused.
#include <doctest/doctest.h>

#include "store_fixture.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<StoreError>(f);
}

}  // namespace

TEST_CASE("subjects: add, list, get; a duplicate and bad fields are refused") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location, "tester");
    SubjectRecord full;
    full.id = "S-001.a_b";
    full.name = "Ana Ñúñez";
    full.sex = 'F';
    full.birth_year = 1961;
    full.notes = "left-handed";
    store->addSubject(full);
    store->addSubject(test::subjectNamed("P2"));

    const auto got = store->subject("S-001.a_b");
    REQUIRE(got);
    CHECK(got->name == full.name);
    CHECK(got->sex == 'F');
    CHECK(got->birth_year == 1961);
    CHECK(got->notes == "left-handed");
    CHECK(got->created_at.size() == 20);  // 2026-12-15T17:40:00Z
    CHECK_FALSE(got->deleted);
    const auto bare = store->subject("P2");
    REQUIRE(bare);
    CHECK_FALSE(bare->name);
    CHECK_FALSE(bare->sex);
    CHECK_FALSE(bare->birth_year);
    CHECK_FALSE(store->subject("nobody"));

    const auto all = store->subjects();
    REQUIRE(all.size() == 2);
    CHECK(all[0].id == "P2");  // ordered by ID
    CHECK(all[1].id == "S-001.a_b");

    CHECK(errorOf([&] {
            store->addSubject(test::subjectNamed("P2"));
          }).find("subject \"P2\" already exists") != std::string::npos);
    for (const char* bad : {"", "has space", "ü", "a/b", "x'; DROP TABLE subjects; --"}) {
      CAPTURE(bad);
      CHECK(errorOf([&] { store->addSubject(test::subjectNamed(bad)); }).find("bad subject ID") !=
            std::string::npos);
    }
    CHECK(errorOf([&] {
            store->addSubject(test::subjectNamed(std::string(65, 'a')));
          }).find("bad subject ID") != std::string::npos);
    store->addSubject(test::subjectNamed(std::string(64, 'a')));
    SubjectRecord odd = test::subjectNamed("P3");
    odd.sex = 'X';
    CHECK(errorOf([&] { store->addSubject(odd); }).find("sex must be F or M") != std::string::npos);
    odd.sex = 'M';
    odd.birth_year = 1879;
    CHECK(errorOf([&] { store->addSubject(odd); }).find("birth year 1879") != std::string::npos);
    odd.birth_year = 3000;
    CHECK(errorOf([&] { store->addSubject(odd); }).find("birth year 3000") != std::string::npos);
    CHECK(store->subjects().size() == 3);
    const VerifyReport r = store->verify();
    CHECK(r.ok);
    CHECK(r.audit_entries == 3);
  });
}

TEST_CASE("removing a subject clears its personal fields and recordings, keeps its exams") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    SubjectRecord s = test::subjectNamed("S1");
    s.name = "Bo";
    s.sex = 'M';
    s.birth_year = 1990;
    s.notes = "phone 555";
    store->addSubject(s);
    store->addSubject(test::subjectNamed("S2"));
    const auto e1 = store->saveExam(test::sampleExam("S1", "2026-01-02T10:00:00Z"));
    const auto e2 = store->saveExam(test::sampleExam("S2", "2026-01-03T10:00:00Z"));

    store->removeSubject("S1");
    const auto gone = store->subject("S1");
    REQUIRE(gone);
    CHECK(gone->deleted);
    CHECK_FALSE(gone->name);
    CHECK_FALSE(gone->sex);
    CHECK_FALSE(gone->birth_year);
    CHECK(gone->notes.empty());
    const auto exam = store->exam(e1);
    REQUIRE(exam);
    CHECK(exam->measurements.size() == 16);
    CHECK(exam->recordings.empty());
    CHECK(store->exam(e2)->recordings.size() == 1);  // another subject's: untouched
    CHECK(store->exams(std::string("S1")).size() == 1);
    CHECK(errorOf([&] {
            store->saveExam(test::sampleExam("S1", "2026-02-01T10:00:00Z"));
          }).find("was removed") != std::string::npos);
    CHECK(errorOf([&] { store->removeSubject("S9"); }).find("no subject \"S9\"") !=
          std::string::npos);
    store->removeSubject("S1");  // again: nothing to do

    const VerifyReport r = store->verify();
    CAPTURE(r.problems.size() ? r.problems[0] : "");
    CHECK(r.ok);
    CHECK(r.audit_entries == 6);  // 2 adds, 2 saves, the removal and the exam it redacted
  });
}
