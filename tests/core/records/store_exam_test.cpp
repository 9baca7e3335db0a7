// Tests the exams of core/records on each back end: saved and read back exactly, refused for an
// unknown subject, updated, listed, and the history's best of N.
#include <doctest/doctest.h>

#include "store_fixture.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<StoreError>(f);
}

void checkSame(const ExamRecord& a, const ExamRecord& b) {
  CHECK(a.id == b.id);
  CHECK(a.subject == b.subject);
  CHECK(a.started_at == b.started_at);
  CHECK(a.ended_at == b.ended_at);
  CHECK(a.examiner == b.examiner);
  CHECK(a.joint == b.joint);
  CHECK(a.side == b.side);
  CHECK(a.protocol == b.protocol);
  CHECK(a.device.model == b.device.model);
  CHECK(a.device.serial == b.device.serial);
  CHECK(a.device.firmware == b.device.firmware);
  CHECK(a.software_version == b.software_version);
  CHECK(a.calibration.json == b.calibration.json);
  CHECK(a.calibration.sha256 == b.calibration.sha256);
  CHECK(a.carriers_json == b.carriers_json);
  CHECK(a.notes == b.notes);
  REQUIRE(a.measurements.size() == b.measurements.size());
  for (std::size_t i = 0; i < a.measurements.size(); ++i) {
    const Measurement &x = a.measurements[i], &y = b.measurements[i];
    CAPTURE(i);
    CHECK(x.side == y.side);
    CHECK(x.direction == y.direction);
    CHECK(x.mode == y.mode);
    CHECK(x.trial == y.trial);
    CHECK(x.min_deg == y.min_deg);  // exactly: the digests depend on it
    CHECK(x.max_deg == y.max_deg);
    CHECK(x.rom_deg == y.rom_deg);
    CHECK(x.confined == y.confined);
    CHECK(x.sd_deg == y.sd_deg);
    CHECK(x.muscle == y.muscle);
    CHECK(x.valid_fraction == y.valid_fraction);
    CHECK(x.frames == y.frames);
    CHECK(x.started_at == y.started_at);
    CHECK(x.duration_s == y.duration_s);
  }
  REQUIRE(a.recordings.size() == b.recordings.size());
  for (std::size_t i = 0; i < a.recordings.size(); ++i) {
    CHECK(a.recordings[i].path == b.recordings[i].path);
    CHECK(a.recordings[i].sha256 == b.recordings[i].sha256);
    CHECK(a.recordings[i].frames == b.recordings[i].frames);
  }
}

// One trial of one direction, for the history tests.
Measurement trial(Side side, const char* direction, ExamMode mode, int n, double rom) {
  Measurement m;
  m.side = side;
  m.direction = direction;
  m.mode = mode;
  m.trial = n;
  m.rom_deg = rom;
  m.sd_deg = rom / 100;
  return m;
}

}  // namespace

TEST_CASE("an exam is saved and read back exactly: all fields, both sides, all trials") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    ExamRecord exam = test::sampleExam("S1", "2026-03-04T09:30:00Z", 3);
    exam.measurements[0].min_deg = -0.0;  // kept as 0: the same value
    exam.measurements[1].max_deg = 1e-300;
    exam.measurements[2].rom_deg = 0.1 + 0.2;
    exam.id = 12345;  // ignored: the store assigns IDs
    exam.id = store->saveExam(exam);
    CHECK(exam.id > 0);
    CHECK(exam.measurements.size() == 24);
    const auto back = store->exam(exam.id);
    REQUIRE(back);
    checkSame(*back, exam);
    CHECK_FALSE(store->exam(exam.id + 1));

    // and again through a second connection (nothing cached)
    store.reset();
    auto again = Store::open(location);
    checkSame(*again->exam(exam.id), exam);
    const VerifyReport r = again->verify();
    CHECK(r.ok);
    CHECK(r.checked_rows == 2);
  });
}

TEST_CASE("an exam of an unknown subject is refused and nothing is written") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const std::string message =
        errorOf([&] { store->saveExam(test::sampleExam("S7", "2026-03-04T09:30:00Z")); });
    CHECK(message == "no subject \"S7\" (add it with `romscope subject add S7`)");
    ExamRecord nan = test::sampleExam("S1", "2026-03-04T09:30:00Z");
    nan.measurements[3].rom_deg = std::nan("");
    CHECK(errorOf([&] { store->saveExam(nan); }).find("measurement 4 (flexion)") !=
          std::string::npos);
    CHECK(store->exams(std::nullopt).empty());
    CHECK(test::rawCount(location, "measurements") == 0);
    CHECK(test::rawCount(location, "recordings") == 0);
    CHECK(store->verify().audit_entries == 1);  // the subject's
  });
}

TEST_CASE("updateExam replaces measurements and recordings (the second side of a bilateral)") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    store->addSubject(test::subjectNamed("S2"));
    ExamRecord exam = test::sampleExam("S1", "2026-03-04T09:30:00Z", 1);
    exam.measurements.resize(4);  // the left side only
    exam.recordings.clear();
    exam.id = store->saveExam(exam);

    ExamRecord both = test::sampleExam("S1", "2026-03-04T09:30:00Z", 1);
    both.id = exam.id;
    both.ended_at = "2026-03-04T10:15:00Z";
    both.notes = "right side added";
    store->updateExam(both);
    checkSame(*store->exam(exam.id), both);
    CHECK(store->exams(std::string("S1")).front().measurements == 8);

    ExamRecord wrong = both;
    wrong.subject = "S2";
    CHECK(errorOf([&] { store->updateExam(wrong); }).find("is of subject \"S1\"") !=
          std::string::npos);
    wrong = both;
    wrong.id = 999;
    CHECK(errorOf([&] { store->updateExam(wrong); }).find("no exam 999") != std::string::npos);
    const VerifyReport r = store->verify();
    CHECK(r.ok);
    CHECK(r.audit_entries == 4);  // 2 subjects, save, update
  });
}

TEST_CASE("exams(subject) and exams(all) are ordered by start time, then ID") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("A"));
    store->addSubject(test::subjectNamed("B"));
    const auto a2 = store->saveExam(test::sampleExam("A", "2026-05-01T08:00:00Z", 1));
    const auto b1 = store->saveExam(test::sampleExam("B", "2026-04-01T08:00:00Z", 1));
    const auto a1 = store->saveExam(test::sampleExam("A", "2026-04-01T08:00:00Z", 1));
    ExamRecord knee = test::sampleExam("A", "2026-06-01T08:00:00Z", 1);
    knee.joint = Joint::Knee;
    knee.side = Side::Right;
    knee.protocol = Protocol::Unilateral;
    knee.measurements.resize(2);
    const auto a3 = store->saveExam(knee);

    const auto of_a = store->exams(std::string("A"));
    REQUIRE(of_a.size() == 3);
    CHECK(of_a[0].id == a1);
    CHECK(of_a[1].id == a2);
    CHECK(of_a[2].id == a3);
    CHECK(of_a[2].joint == Joint::Knee);
    CHECK(of_a[2].side == Side::Right);
    CHECK(of_a[2].protocol == Protocol::Unilateral);
    CHECK(of_a[2].measurements == 2);
    CHECK(of_a[0].measurements == 8);
    CHECK(of_a[0].started_at == "2026-04-01T08:00:00Z");
    const auto all = store->exams(std::nullopt);
    REQUIRE(all.size() == 4);
    CHECK(all[0].id == std::min(a1, b1));  // same start: by ID
    CHECK(all[1].id == std::max(a1, b1));
    CHECK(all[3].id == a3);
    CHECK(store->exams(std::string("nobody")).empty());
    CHECK(all[3].joint == Joint::Knee);
    CHECK(all[3].measurements == 2);
    CHECK(all[0].subject == (a1 < b1 ? "A" : "B"));

    // the latest N, still in time order; counts
    const auto latest = store->exams(ExamQuery{std::nullopt, 2});
    REQUIRE(latest.size() == 2);
    CHECK(latest[0].id == a2);
    CHECK(latest[1].id == a3);
    const auto latest_a = store->exams(ExamQuery{std::string("A"), 2});
    REQUIRE(latest_a.size() == 2);
    CHECK(latest_a[0].id == a2);
    CHECK(latest_a[1].id == a3);
    CHECK(store->exams(ExamQuery{std::string("B"), 5}).size() == 1);
    CHECK(store->exams(ExamQuery{std::nullopt, 10}).size() == 4);
    CHECK(store->examCount(std::nullopt) == 4);
    CHECK(store->examCount(std::string("A")) == 3);
    CHECK(store->examCount(std::string("nobody")) == 0);
  });
}

TEST_CASE("the listing reads back text that its wire format must escape") {
  // PostgreSQL lists every exam with COPY, whose text format escapes tabs, newlines and
  // backslashes: a start time edited to hold them comes back as it is in the row
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("A"));
    const auto id = store->saveExam(test::sampleExam("A", "2026-05-01T08:00:00Z", 1));
    const bool pg = location.kind == StoreLocation::Kind::Postgresql;
    const std::string ch = pg ? "chr" : "char";
    test::rawSql(location, "UPDATE exams SET started_at = '2026' || " + ch + "(9) || 'a\\b' || " +
                               ch + "(10) || " + ch + "(13) || 'é' || " + ch + "(8)");
    const auto all = store->exams(std::nullopt);
    REQUIRE(all.size() == 1);
    CHECK(all[0].id == id);
    CHECK(all[0].started_at == "2026\ta\\b\n\ré\b");
    CHECK(store->exams(std::string("A"))[0].started_at == all[0].started_at);
  });
}

TEST_CASE("history: per exam the best trial of each direction and mode, in time order") {
  test::forEachBackend([&](const StoreLocation& location) {
    auto store = Store::open(location);
    store->addSubject(test::subjectNamed("S1"));
    const auto L = Side::Left, R = Side::Right;
    const auto act = ExamMode::Active, pas = ExamMode::Passive;
    ExamRecord later = test::sampleExam("S1", "2026-02-01T10:00:00Z");
    later.measurements = {trial(L, "flexion", act, 1, 110), trial(L, "flexion", act, 2, 125),
                          trial(L, "flexion", act, 3, 118), trial(L, "flexion", pas, 1, 130),
                          trial(R, "flexion", act, 1, 140), trial(L, "extension", act, 1, 5)};
    ExamRecord earlier = test::sampleExam("S1", "2026-01-01T10:00:00Z");
    earlier.measurements = {trial(L, "flexion", act, 1, 90), trial(L, "flexion", act, 2, 90)};
    ExamRecord knee = test::sampleExam("S1", "2026-01-15T10:00:00Z");
    knee.joint = Joint::Knee;
    knee.measurements = {trial(L, "flexion", act, 1, 60)};
    ExamRecord right_only = test::sampleExam("S1", "2026-01-20T10:00:00Z");
    right_only.measurements = {trial(R, "flexion", act, 1, 80)};
    const auto id_later = store->saveExam(later);
    const auto id_earlier = store->saveExam(earlier);
    store->saveExam(knee);
    store->saveExam(right_only);

    const auto h = store->history("S1", Joint::Elbow, Side::Left);
    REQUIRE(h.size() == 4);
    CHECK(h[0].exam == id_earlier);
    CHECK(h[0].rom_deg == 90);
    CHECK(h[0].trials == 2);
    CHECK(h[0].started_at == "2026-01-01T10:00:00Z");
    CHECK(h[1].exam == id_later);
    CHECK(h[1].direction == "flexion");
    CHECK(h[1].mode == act);
    CHECK(h[1].rom_deg == 125);
    CHECK(h[1].sd_deg == doctest::Approx(1.25));
    CHECK(h[1].trials == 3);
    CHECK(h[2].mode == pas);
    CHECK(h[2].rom_deg == 130);
    CHECK(h[3].direction == "extension");
    CHECK(h[3].trials == 1);
    CHECK(store->history("S1", Joint::Elbow, Side::Right).size() == 2);
    CHECK(store->history("S1", Joint::Knee, Side::Left).size() == 1);
    CHECK(store->history("S1", Joint::Hip, Side::Left).empty());
    CHECK(store->history("S9", Joint::Elbow, Side::Left).empty());
  });
}
