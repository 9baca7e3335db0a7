#pragma once
// Plain-text views of the records for the terminal: an exam with both sides side by side and
// the protocol's missing items, a subject list, a history table.
#include <string>
#include <vector>

#include "core/exam/exam_record.h"
#include "core/records/store.h"

namespace romscope::app {

std::string examText(const ExamRecord& exam);
std::string examListText(const std::vector<ExamSummary>& exams);
std::string subjectListText(const std::vector<SubjectRecord>& subjects);
std::string historyText(const std::string& subject, Joint joint, Side side,
                        const std::vector<HistoryPoint>& points);
std::string historyJson(const std::string& subject, Joint joint, Side side,
                        const std::vector<HistoryPoint>& points);
std::string subjectListJson(const std::vector<SubjectRecord>& subjects);
std::string examListJson(const std::vector<ExamSummary>& exams);

}  // namespace romscope::app
