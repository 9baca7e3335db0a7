// Tests the trial traces of schema version 3 on each back end: kept and read back bit for bit,
// replaced with the exam, covered by the audit digest, and an older store migrated without
// touching the digests of exams that have none.
#include <cmath>

#include <doctest/doctest.h>

#include "core/exam/trial_trace.h"
#include "store_fixture.h"

using namespace romscope;

namespace {

TrialTrace traceOf(Side side, ExamMode mode, const std::string& started_at, double peak) {
  TraceBuilder b;
  b.reset(side, mode, started_at);
  for (int i = 0; i < 600; ++i)
    b.add(i / 60.0, {peak * std::sin(i / 100.0), -1.25, i % 50 == 0 ? NAN : 0.01 * i}, i % 97 != 0);
  return b.trace();
}

ExamRecord tracedExam(const std::string& subject, const std::string& started_at) {
  ExamRecord e = test::sampleExam(subject, started_at);
  e.traces.push_back(traceOf(Side::Left, ExamMode::Active, started_at, 120.3));
  e.traces.push_back(traceOf(Side::Right, ExamMode::Passive, started_at, 131.7));
  return e;
}

}  // namespace

TEST_CASE("traces are kept with their exam and read back bit for bit") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const ExamRecord saved = tracedExam("S1", "2026-12-19T10:00:00Z");
    const std::int64_t id = store->saveExam(saved);
    const auto back = store->exam(id);
    REQUIRE(back);
    REQUIRE(back->traces.size() == 2);
    CHECK(back->traces[0] == saved.traces[0]);
    CHECK(back->traces[1] == saved.traces[1]);
    CHECK(test::rawCount(location, "trial_traces") == 2);

    // an update replaces them, as it replaces the measurements
    ExamRecord changed = *back;
    changed.traces.pop_back();
    changed.traces[0].buckets[3].hi_cdeg[0] += 1;
    store->updateExam(changed);
    const auto again = store->exam(id);
    REQUIRE(again->traces.size() == 1);
    CHECK(again->traces[0] == changed.traces[0]);
    CHECK(test::rawCount(location, "trial_traces") == 1);
    CHECK(store->verify().ok);
  });
}

TEST_CASE("a trace edited behind the store's back is found by verify") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const std::int64_t id = store->saveExam(tracedExam("S1", "2026-12-19T10:00:00Z"));
    REQUIRE(store->verify().ok);
    SUBCASE("one value in the buckets") {
      // the first bucket's time 0 becomes 0 of a different first value: "0,<lo>…" → "0,9999…"
      const auto e = store->exam(id);
      std::string text = traceBucketsText(e->traces[0]);
      text.replace(text.find(',') + 1, text.find(',', text.find(',') + 1) - text.find(',') - 1,
                   "-9999");
      test::rawSql(location, "UPDATE trial_traces SET buckets = '" + text +
                                 "' WHERE id = (SELECT min(id) FROM trial_traces)");
    }
    SUBCASE("the bucket width") {
      test::rawSql(location, "UPDATE trial_traces SET bucket_ms = 25");
    }
    const VerifyReport r = store->verify();
    CAPTURE(test::problemsOf(r));
    CHECK_FALSE(r.ok);
    REQUIRE(r.problems.size() == 1);
    CHECK(r.problems[0].find("exam " + std::to_string(id) + ": its content does not match") == 0);
  });
}

TEST_CASE("a damaged trace row is named when the exam is read") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const std::int64_t id = store->saveExam(tracedExam("S1", "2026-12-19T10:00:00Z"));
    test::rawSql(location,
                 "UPDATE trial_traces SET buckets = '0,1,2' WHERE id = (SELECT max(id) FROM "
                 "trial_traces)");
    std::string message;
    try {
      store->exam(id);
    } catch (const StoreError& e) {
      message = e.what();
    }
    CHECK(message.find("trace 2: bucket 1: expected") != std::string::npos);
  });
}

TEST_CASE("a version 2 store gains traces; its exams keep their digests and verify") {
  test::forEachBackend([&](const StoreLocation& location) {
    std::int64_t old_id = 0;
    {
      auto v2 = Store::openAtVersion(location, 2);
      v2->addSubject(test::subjectNamed("S1"));
      // traces given to a version 2 store are not kept (it has nowhere to keep them)
      old_id = v2->saveExam(tracedExam("S1", "2025-01-01T10:00:00Z"));
      CHECK(v2->exam(old_id)->traces.empty());
      CHECK(v2->verify().ok);
    }
    const long audit_before = test::rawCount(location, "audit");
    auto store = Store::open(location);
    CHECK(store->schemaVersion() == Store::kSchemaVersion);
    CHECK(test::rawCount(location, "audit") == audit_before);  // nothing to re-digest
    CHECK(store->verify().ok);
    CHECK(store->exam(old_id)->traces.empty());
    const std::int64_t id = store->saveExam(tracedExam("S1", "2026-12-19T10:00:00Z"));
    CHECK(store->exam(id)->traces.size() == 2);
    CHECK(store->verify().ok);
  });
}
