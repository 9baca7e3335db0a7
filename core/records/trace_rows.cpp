// Trial traces to rows and back (schema version 3): one row per trial, its buckets as text.
#include <algorithm>

#include "core/exam/trial_trace.h"
#include "core/records/rows.h"

namespace romscope::records {

void insertTraces(Db& db, std::int64_t exam_id, const std::vector<TrialTrace>& traces) {
  if (traces.empty() || db.version < 3) return;  // no traces before version 3
  const std::size_t n = traces.size();
  std::vector<long long> exam(n, exam_id);
  std::vector<std::string> side(n), mode(n), started_at(n), buckets(n);
  std::vector<int> bucket_ms(n);
  for (std::size_t i = 0; i < n; ++i) {
    side[i] = sideName(traces[i].side);
    mode[i] = examModeName(traces[i].mode);
    started_at[i] = traces[i].started_at;
    bucket_ms[i] = traces[i].bucket_ms;
    buckets[i] = traceBucketsText(traces[i]);
  }
  db.sql << "INSERT INTO trial_traces (exam_id, side, mode, started_at, bucket_ms, buckets) "
            "VALUES (:e, :s, :m, :t, :w, :b)",
      soci::use(exam), soci::use(side), soci::use(mode), soci::use(started_at),
      soci::use(bucket_ms), soci::use(buckets);
}

void deleteTraces(Db& db, std::int64_t exam_id) {
  if (db.version < 3) return;
  const long long id = exam_id;
  db.sql << "DELETE FROM trial_traces WHERE exam_id = :id", soci::use(id);
}

void loadTraces(Db& db, std::vector<LoadedExam>& exams, std::int64_t first_id,
                std::int64_t last_id) {
  if (db.version < 3) return;
  const long long first = first_id, last = last_id;
  long long exam = 0;
  std::string side, mode, started_at, buckets;
  int bucket_ms = 0;
  soci::statement st =
      (db.sql.prepare << "SELECT exam_id, side, mode, started_at, bucket_ms, buckets FROM "
                         "trial_traces WHERE exam_id >= :first AND exam_id <= :last "
                         "ORDER BY exam_id, id",
       soci::into(exam), soci::into(side), soci::into(mode), soci::into(started_at),
       soci::into(bucket_ms), soci::into(buckets), soci::use(first), soci::use(last));
  st.execute();
  while (st.fetch()) {
    const auto it =
        std::lower_bound(exams.begin(), exams.end(), exam,
                         [](const LoadedExam& x, long long v) { return x.record.id < v; });
    if (it == exams.end() || it->record.id != exam) continue;
    TrialTrace t;
    t.started_at = started_at;
    t.bucket_ms = bucket_ms;
    const auto s = parseSide(side);
    const auto m = parseExamMode(mode);
    std::string problem = !s   ? "unknown trace side \"" + side + "\""
                          : !m ? "unknown trace mode \"" + mode + "\""
                               : parseTraceBuckets(buckets, &t);
    if (!problem.empty()) {
      if (it->problem.empty())
        it->problem = "trace " + std::to_string(it->record.traces.size() + 1) + ": " + problem;
      continue;
    }
    t.side = *s;
    t.mode = *m;
    it->record.traces.push_back(std::move(t));
  }
}

}  // namespace romscope::records
