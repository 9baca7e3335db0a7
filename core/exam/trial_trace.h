#pragma once
// Building and checking trial traces (TrialTrace, in exam_record.h): min/max buckets of the three
// clinical angles, fed frame by frame by ExamRun.
#include <array>
#include <string>
#include <string_view>

#include "core/exam/exam_record.h"

namespace romscope {

// Builds a trace frame by frame. Buckets start at 50 ms (20 per second, the finest a printed plot
// shows); past kMaxBuckets the width doubles and neighbours merge, so a trial left running for
// an hour still keeps a bounded trace with its extremes.
class TraceBuilder {
 public:
  static constexpr std::size_t kMaxBuckets = 4096;
  void reset(Side side, ExamMode mode, std::string started_at);
  // time_s from the trial's start; NaN angles and invalid frames leave only the time.
  void add(double time_s, const std::array<double, 3>& clinical_deg, bool valid);
  const TrialTrace& trace() const { return trace_; }

 private:
  void coarsen();
  TrialTrace trace_;
};

// Checks a trace read from a store or a file: widths > 0, times increasing multiples of the
// width, lo ≤ hi, both or neither kNone. Returns what is wrong, empty when it is sound.
std::string traceProblem(const TrialTrace& trace);

// The buckets as text, as stores keep them: per bucket "t,lo1,lo2,lo3,hi1,hi2,hi3" (integers,
// "n" for none), buckets separated by ';'. parse replaces trace->buckets; returns what is wrong
// (with the bucket's number), empty when the text is sound.
std::string traceBucketsText(const TrialTrace& trace);
std::string parseTraceBuckets(std::string_view text, TrialTrace* trace);

// The measurements of `exam` a trace belongs to: same side, mode and start.
bool traceCovers(const TrialTrace& trace, const Measurement& m);

}  // namespace romscope
