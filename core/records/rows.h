#pragma once
// Records to rows and back: the SQL of subjects and exams. The callers hold the transaction;
// SOCI errors pass through (the Store turns them into StoreError).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/records/sql.h"

namespace romscope::records {

// Subjects. `id` empty: all, ordered by ID.
void insertSubject(Db& db, const SubjectRecord& subject);
std::vector<SubjectRecord> loadSubjects(Db& db, const std::string& id = "");
// Clears the personal fields, marks the subject deleted and deletes its exams' recordings rows;
// returns the IDs of the exams whose recordings went.
std::vector<std::int64_t> redactSubject(Db& db, const std::string& id);

// Exams. insert: the exam row with its measurements and recordings; returns the new ID.
// replace: the exam row's fields (all but the subject) and its measurements and recordings.
std::int64_t insertExam(Db& db, const ExamRecord& exam);
void replaceExam(Db& db, const ExamRecord& exam);

struct LoadedExam {
  ExamRecord record;
  int stored_measurements = 0;  // the count the exams row keeps for listing
  std::string problem;          // a stored value this romscope cannot read (an unknown joint, …)
};
// The exams with first ≤ id ≤ last, in ID order, with their measurements and recordings.
std::vector<LoadedExam> loadExams(Db& db, std::int64_t first, std::int64_t last);
// The ID of the `count`-th exam after `after` (or the last one), 0 when there is none: the end of
// the next chunk of loadExams.
std::int64_t examIdAfter(Db& db, std::int64_t after, int count);

// Trial traces (schema version 3; nothing before it). load appends to each exam's traces in the
// order they were saved; a trace that does not parse becomes the exam's problem.
void insertTraces(Db& db, std::int64_t exam_id, const std::vector<TrialTrace>& traces);
void deleteTraces(Db& db, std::int64_t exam_id);
void loadTraces(Db& db, std::vector<LoadedExam>& exams, std::int64_t first, std::int64_t last);

std::vector<ExamSummary> listExams(Db& db, const ExamQuery& query);
std::size_t countExams(Db& db, const std::optional<std::string>& subject);
std::vector<HistoryPoint> loadHistory(Db& db, const std::string& subject, Joint joint, Side side);

}  // namespace romscope::records
