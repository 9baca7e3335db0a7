#pragma once
// The report's sections, each drawn at the canvas cursor and moving it down (exam_report.cpp
// calls them in order).
#include <optional>
#include <string>

#include "render/report/exam_report.h"
#include "render/report/report_canvas.h"

namespace romscope::report {

inline constexpr double kContentWidthPt = kA4WidthPt - 2 * kMarginPt;

void drawTitle(Canvas& c, const ReportInput& in);
void drawRunningHeader(Canvas& c, const ReportInput& in);
void drawFooter(Canvas& c, const ReportInput& in);
void drawIdentity(Canvas& c, const ReportInput& in);
// One exam's section: what was examined, how, the ROM per direction, the chart, the grading and
// every trial.
void drawExamHeading(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawMethod(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawRomTable(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawRomChart(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawGrading(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawTrials(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawTracePlots(Canvas& c, const ReportInput& in, const ReportExam& x);
void drawAudit(Canvas& c, const ReportInput& in);
void drawSignatures(Canvas& c, const ReportInput& in);

// A section heading; keeps at least `keep` points of what follows on the same page.
void heading(Canvas& c, const std::string& text, double keep = 60);
std::string formatDeg(std::optional<double> deg, int decimals = 1);

// The directions the report lists, in order: the graded ones (CN-2016) or those measured.
std::vector<std::string> reportDirections(const ReportInput& in, const ReportExam& x);
std::string dateOf(const std::string& iso);  // "2026-12-15T10:00:00Z" → "2026-12-15 10:00 UTC"

}  // namespace romscope::report
