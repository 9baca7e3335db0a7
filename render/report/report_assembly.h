#pragma once
// What a report shows, assembled from the store: the exams (of one subject), each graded, with
// its method lines, the subject, the settings file, the data digest. Shared by `romscope report`
// and the visualiser's Report button.
#include <string>
#include <vector>

#include "core/records/store.h"
#include "render/report/exam_report.h"

namespace romscope::report {

// The settings file: `path`, else $XDG_CONFIG_HOME/romscope/report.json (~/.config) when it
// exists, else none. Throws InputError naming the file for bad JSON or an unknown field.
ReportSettings loadReportSettings(const std::string& path);

struct ReportRequest {
  std::vector<std::int64_t> exam_ids;
  Language lang = Language::English;
  Standard standard = Standard::Cn2016;
  ReportSettings settings;
  std::string software_version;
};

// Throws StoreError for a missing exam, std::invalid_argument for exams of different subjects or
// one given twice. An exam that cannot be graded (a direction without a passive trial) is still
// reported, with grade_error saying why.
ReportInput assembleReport(Store& store, const ReportRequest& request);

// "exam-12.pdf", "exam-12-13.pdf": the visualiser's default name.
std::string defaultReportName(const std::vector<std::int64_t>& exam_ids);

}  // namespace romscope::report
