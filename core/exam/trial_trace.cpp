#include "core/exam/trial_trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace romscope {
namespace {

constexpr std::int32_t kFirstBucketMs = 50;
// ±21 million degrees: any finite reading a pipeline gives fits; beyond it is not an angle
constexpr double kMaxCdeg = 2.0e9;

std::int32_t centidegrees(double deg) {
  return static_cast<std::int32_t>(std::clamp(std::round(deg * 100.0), -kMaxCdeg, kMaxCdeg));
}

void merge(TraceBucket* into, const TraceBucket& from) {
  for (std::size_t k = 0; k < 3; ++k) {
    if (from.lo_cdeg[k] == TraceBucket::kNone) continue;
    if (into->lo_cdeg[k] == TraceBucket::kNone) {
      into->lo_cdeg[k] = from.lo_cdeg[k];
      into->hi_cdeg[k] = from.hi_cdeg[k];
      continue;
    }
    into->lo_cdeg[k] = std::min(into->lo_cdeg[k], from.lo_cdeg[k]);
    into->hi_cdeg[k] = std::max(into->hi_cdeg[k], from.hi_cdeg[k]);
  }
}

}  // namespace

void TraceBuilder::reset(Side side, ExamMode mode, std::string started_at) {
  trace_ = TrialTrace{side, mode, std::move(started_at), kFirstBucketMs, {}};
}

void TraceBuilder::add(double time_s, const std::array<double, 3>& clinical_deg, bool valid) {
  if (!std::isfinite(time_s)) return;
  const double ms = std::max(0.0, time_s * 1000.0);
  if (ms > 2.0e9) return;  // past 24 days of one trial: nothing to plot
  const auto width = static_cast<double>(trace_.bucket_ms);
  const auto start = static_cast<std::int32_t>(std::floor(ms / width) * width);
  if (trace_.buckets.empty() || trace_.buckets.back().t_ms < start) {
    if (trace_.buckets.size() == kMaxBuckets) {
      coarsen();
      add(time_s, clinical_deg, valid);
      return;
    }
    TraceBucket b;
    b.t_ms = start;
    trace_.buckets.push_back(b);
  }
  if (!valid) return;
  TraceBucket sample;
  for (std::size_t k = 0; k < 3; ++k)
    if (std::isfinite(clinical_deg[k]))
      sample.lo_cdeg[k] = sample.hi_cdeg[k] = centidegrees(clinical_deg[k]);
  merge(&trace_.buckets.back(), sample);
}

void TraceBuilder::coarsen() {
  trace_.bucket_ms *= 2;
  std::vector<TraceBucket> out;
  out.reserve(trace_.buckets.size() / 2 + 1);
  for (const TraceBucket& b : trace_.buckets) {
    const std::int32_t start = b.t_ms / trace_.bucket_ms * trace_.bucket_ms;
    if (out.empty() || out.back().t_ms < start) {
      TraceBucket merged;
      merged.t_ms = start;
      out.push_back(merged);
    }
    merge(&out.back(), b);
  }
  trace_.buckets = std::move(out);
}

std::string traceProblem(const TrialTrace& trace) {
  if (trace.bucket_ms <= 0) return "bucket width " + std::to_string(trace.bucket_ms) + " ms";
  std::int32_t last = -1;
  for (std::size_t i = 0; i < trace.buckets.size(); ++i) {
    const TraceBucket& b = trace.buckets[i];
    const std::string where = "bucket " + std::to_string(i + 1);
    if (b.t_ms <= last || b.t_ms % trace.bucket_ms != 0)
      return where + ": time " + std::to_string(b.t_ms) +
             " ms is not after the last bucket on "
             "the " +
             std::to_string(trace.bucket_ms) + " ms grid";
    last = b.t_ms;
    for (std::size_t k = 0; k < 3; ++k) {
      const bool lo_none = b.lo_cdeg[k] == TraceBucket::kNone;
      const bool hi_none = b.hi_cdeg[k] == TraceBucket::kNone;
      const std::string angle = where + ": angle " + std::to_string(k + 1);
      if (lo_none != hi_none) return angle + " has a minimum or a maximum, not both";
      if (!lo_none && b.lo_cdeg[k] > b.hi_cdeg[k])
        return angle + " has its minimum above its maximum";
    }
  }
  return "";
}

bool traceCovers(const TrialTrace& trace, const Measurement& m) {
  return trace.side == m.side && trace.mode == m.mode && trace.started_at == m.started_at;
}

std::string traceBucketsText(const TrialTrace& trace) {
  std::string out;
  out.reserve(trace.buckets.size() * 40);
  const auto put = [&out](std::int32_t v) {
    if (v == TraceBucket::kNone) {
      out += 'n';
      return;
    }
    char buf[16];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
  };
  for (std::size_t i = 0; i < trace.buckets.size(); ++i) {
    const TraceBucket& b = trace.buckets[i];
    if (i) out += ';';
    put(b.t_ms);
    for (std::int32_t v : b.lo_cdeg) out += ',', put(v);
    for (std::int32_t v : b.hi_cdeg) out += ',', put(v);
  }
  return out;
}

std::string parseTraceBuckets(std::string_view text, TrialTrace* trace) {
  std::vector<TraceBucket> buckets;
  const char* p = text.data();
  const char* const end = text.data() + text.size();
  const auto value = [&](std::int32_t* v, bool none_allowed) {
    if (none_allowed && p < end && *p == 'n') {
      *v = TraceBucket::kNone;
      ++p;
      return true;
    }
    const auto r = std::from_chars(p, end, *v);
    if (r.ec != std::errc() || (*v == TraceBucket::kNone)) return false;
    p = r.ptr;
    return true;
  };
  while (p < end) {
    TraceBucket b;
    bool ok = value(&b.t_ms, false);
    for (std::size_t k = 0; ok && k < 6; ++k) {
      ok = p < end && *p == ',';
      if (ok) ++p;
      ok = ok && value(k < 3 ? &b.lo_cdeg[k] : &b.hi_cdeg[k - 3], true);
    }
    std::size_t bad = ok ? 0 : buckets.size() + 1;  // the number of the bucket at fault
    if (ok && p < end) {
      if (*p != ';')
        bad = buckets.size() + 1;
      else if (++p == end)
        bad = buckets.size() + 2;  // a separator with nothing after it
    }
    if (bad)
      return "bucket " + std::to_string(bad) +
             ": expected \"t,lo1,lo2,lo3,hi1,hi2,hi3\" (integers or n)";
    buckets.push_back(b);
  }
  trace->buckets = std::move(buckets);
  return traceProblem(*trace);
}

}  // namespace romscope
