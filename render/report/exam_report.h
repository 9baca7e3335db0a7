#pragma once
// The signed-off exam report (romscope report): an A4 PDF drawn with cairo and pango, fonts
// embedded (a CJK subset for 中文), in Chinese or English, one section per exam (joint). The
// caller assembles what it shows (ReportInput); this draws it. The PDF carries a stamp in its
// Keywords — the exam IDs and the SHA-256 of the report's data — that `romscope verify` reads
// back and recomputes.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/exam/exam_record.h"
#include "core/grading/grade.h"
#include "core/joints/language.h"
#include "core/records/store.h"

namespace romscope::report {

// From the settings file (institution, examiner; `report --settings`).
struct ReportSettings {
  std::string institution;
  std::string department;
  std::string address;
  std::string examiner;  // overrides the exam's examiner where given
  std::string reviewer;
};

// One exam (one joint, one or both sides) of the report, with its grading.
struct ReportExam {
  ExamRecord exam;
  std::optional<GradeResult> cn2016;  // with Standard::Cn2016, when the exam could be graded
  std::optional<AaosResult> aaos;     // with Standard::Aaos
  std::string grade_error;            // why there is no grading (missing passive trials …)
  std::vector<std::string> method;    // lines: carriers, calibration, sequence, neutral
};

struct ReportInput {
  Language lang = Language::English;
  Standard standard = Standard::Cn2016;
  ReportSettings settings;
  SubjectRecord subject;
  std::vector<ReportExam> exams;  // of the one subject, each joint in its own section
  std::string generated_at;       // ISO 8601 UTC
  std::string software_version;
  std::string data_sha256;         // reportDataDigest(the exams)
  std::string measurement_sha256;  // reportMeasurementDigest(the exams)
  std::string signer_subject;      // the certificate the file will be signed with
  std::string signer_fingerprint;  // its SHA-256; empty: the report is not signed
};

// The stamp in the PDF's Keywords: "romscope-report exam=ID[,ID…] data-sha256=HEX
// measurements-sha256=HEX" (reports before signing lack the last).
struct ReportStamp {
  std::vector<std::int64_t> exam_ids;
  std::string data_sha256;
  std::string measurement_sha256;  // empty in older reports
};
std::string formatStamp(const ReportStamp& stamp);
// Reads the stamp back from a PDF that romscope wrote; nullopt when there is none. Throws
// InputError naming the file when it cannot be read or is not a PDF.
std::optional<ReportStamp> readStamp(const std::string& pdf_path);
std::optional<ReportStamp> findStamp(std::string_view pdf_bytes);

// The PDF's bytes (the caller signs and writes them). Throws InputError when cairo fails.
std::string renderExamReport(const ReportInput& input);

}  // namespace romscope::report
