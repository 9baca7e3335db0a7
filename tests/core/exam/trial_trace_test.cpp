// Tests core/exam/trial_trace.cpp: min/max buckets, the coarsening past the bucket limit, the
// text form stores keep, and what a damaged text is told.
#include "core/exam/trial_trace.h"

#include <cmath>

#include <doctest/doctest.h>

using namespace romscope;

namespace {

std::array<double, 3> angles(double a, double b, double c) {
  return {a, b, c};
}

}  // namespace

TEST_CASE("each bucket keeps the least and greatest value of each angle, none when invalid") {
  TraceBuilder b;
  b.reset(Side::Left, ExamMode::Active, "2026-12-19T10:00:00Z");
  b.add(0.000, angles(1.004, -2, NAN), true);
  b.add(0.020, angles(3.0, -5.555, NAN), true);
  b.add(0.049, angles(99, 99, 99), false);  // invalid: only the time counts
  b.add(0.051, angles(7, 0, 1), false);
  b.add(0.120, angles(-1.5, 0, 1e30), true);
  const TrialTrace& t = b.trace();
  CHECK(t.side == Side::Left);
  CHECK(t.started_at == "2026-12-19T10:00:00Z");
  REQUIRE(t.buckets.size() == 3);
  CHECK(t.buckets[0].t_ms == 0);
  CHECK(t.buckets[0].lo_cdeg == std::array<std::int32_t, 3>{100, -556, TraceBucket::kNone});
  CHECK(t.buckets[0].hi_cdeg == std::array<std::int32_t, 3>{300, -200, TraceBucket::kNone});
  CHECK(t.buckets[1].t_ms == 50);
  CHECK(t.buckets[1].lo_cdeg[0] == TraceBucket::kNone);  // a gap stays a gap
  CHECK(t.buckets[2].t_ms == 100);
  CHECK(t.buckets[2].lo_cdeg[0] == -150);
  CHECK(t.buckets[2].hi_cdeg[2] == 2000000000);  // clamped, never the kNone sentinel
  CHECK(traceProblem(t).empty());
}

TEST_CASE("a long trial coarsens: bounded buckets, the extremes kept") {
  TraceBuilder b;
  b.reset(Side::Right, ExamMode::Passive, "t");
  // 15 minutes at 60 Hz, a 0.2 Hz sine of 80° with one spike of 123.45° at 400 s
  const long frames = 15 * 60 * 60;
  for (long i = 0; i < frames; ++i) {
    const double s = static_cast<double>(i) / 60.0;
    const double v = i == 24000 ? 123.45 : 80 * std::sin(2 * M_PI * 0.2 * s);
    b.add(s, angles(v, -v, 0), true);
  }
  const TrialTrace& t = b.trace();
  CHECK(t.buckets.size() <= TraceBuilder::kMaxBuckets);
  CHECK(t.buckets.size() > TraceBuilder::kMaxBuckets / 2);
  CHECK(t.bucket_ms == 400);  // 50 → 100 → 200 → 400 ms
  std::int32_t hi = INT32_MIN, lo = INT32_MAX;
  for (const TraceBucket& k : t.buckets) {
    hi = std::max(hi, k.hi_cdeg[0]);
    lo = std::min(lo, k.lo_cdeg[0]);
  }
  CHECK(hi == 12345);
  CHECK(lo == -8000);
  CHECK(traceProblem(t).empty());
}

TEST_CASE("the text form reads back bit for bit") {
  TraceBuilder b;
  b.reset(Side::Right, ExamMode::Active, "t");
  for (int i = 0; i < 500; ++i)
    b.add(i / 60.0, angles(i * 0.37, -i * 0.011, i % 7 == 0 ? NAN : 3.14159), i < 100 || i > 120);
  const TrialTrace& t = b.trace();
  const std::string text = traceBucketsText(t);
  CHECK(text.find('n') != std::string::npos);
  TrialTrace back;
  back.side = t.side;
  back.mode = t.mode;
  back.started_at = t.started_at;
  back.bucket_ms = t.bucket_ms;
  CHECK(parseTraceBuckets(text, &back).empty());
  CHECK(back == t);
  TrialTrace empty;
  CHECK(traceBucketsText(empty).empty());
  CHECK(parseTraceBuckets("", &empty).empty());
}

TEST_CASE("a damaged text says which bucket and what is wrong") {
  TrialTrace t;
  CHECK(parseTraceBuckets("0,1,2,3,4,5,6;50,1,2,3", &t) ==
        "bucket 2: expected \"t,lo1,lo2,lo3,hi1,hi2,hi3\" (integers or n)");
  CHECK(parseTraceBuckets("0,1,2,3,4,5,6;", &t).find("bucket 2:") == 0);
  CHECK(parseTraceBuckets("0,1,2,3,4,5,x", &t).find("bucket 1:") == 0);
  CHECK(parseTraceBuckets("n,1,2,3,4,5,6", &t).find("bucket 1:") == 0);  // time is never none
  CHECK(parseTraceBuckets("0,1,2,3,4,5,6,7", &t).find("bucket 1:") == 0);
  CHECK(parseTraceBuckets("0,5,2,3,4,5,6", &t) ==
        "bucket 1: angle 1 has its minimum above its maximum");
  CHECK(parseTraceBuckets("0,n,2,3,4,5,6", &t) ==
        "bucket 1: angle 1 has a minimum or a maximum, not both");
  CHECK(parseTraceBuckets("50,1,2,3,4,5,6;50,1,2,3,4,5,6", &t).find("bucket 2: time 50 ms") == 0);
  CHECK(
      parseTraceBuckets("30,1,2,3,4,5,6", &t).find("not after the last bucket on the 50 ms grid") !=
      std::string::npos);
  t.bucket_ms = 0;
  CHECK(parseTraceBuckets("", &t) == "bucket width 0 ms");
}
