#include "render/report/report_sections.h"

#include <cstdio>

#include "core/io/angle_text.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

const TextStyle kKey{8, false, Align::Left, 0.35};
const TextStyle kValue{9, false, Align::Left, 0};

// Rows of key/value pairs in three columns; returns the height used.
double keyValueColumns(Canvas& c, double y,
                       const std::vector<std::vector<std::pair<std::string, std::string>>>& cols) {
  static constexpr double kShare[] = {0.30, 0.33, 0.37};  // the device column has long values
  double tallest = 0, x = kMarginPt;
  for (std::size_t k = 0; k < cols.size() && k < 3; ++k) {
    const double col_w = kContentWidthPt * kShare[k];
    double yy = y;
    for (const auto& [key, value] : cols[k]) {
      c.text(x, yy, 54, key, kKey);
      yy += c.text(x + 56, yy, col_w - 60, value.empty() ? "—" : value, kValue) + 2;
    }
    tallest = std::max(tallest, yy - y);
    x += col_w;
  }
  return tallest;
}

}  // namespace

std::string dateOf(const std::string& iso) {
  if (iso.size() < 16) return iso;
  return iso.substr(0, 10) + " " + iso.substr(11, 5) + " UTC";
}

std::string examIds(const ReportInput& in) {
  std::string ids;
  for (const ReportExam& x : in.exams) ids += (ids.empty() ? "" : ", ") + std::to_string(x.exam.id);
  return ids;
}

// One examiner everywhere in a report: the settings' where given (who signs it), else the exam's.
std::string examinerOf(const ReportInput& in) {
  if (!in.settings.examiner.empty()) return in.settings.examiner;
  return in.exams.empty() ? "" : in.exams.front().exam.examiner;
}

std::string examinerOf(const ReportInput& in, const ExamRecord& exam) {
  if (!in.settings.examiner.empty()) return in.settings.examiner;
  return exam.examiner.empty() ? labels(in.lang).not_given : exam.examiner;
}

// the number the report's tables and charts show; a reading of -0.02 is "0.0", not "-0.0"
std::string formatDeg(std::optional<double> deg, int decimals) {
  return deg ? numberText(*deg, decimals) : "—";
}

void heading(Canvas& c, const std::string& text, double keep) {
  const TextStyle style{11, true};
  // the heading's own height and `keep` of what it heads, or both go to the next page
  c.need(6 + c.textHeight(kContentWidthPt, text, style) + 5 + keep);
  c.y += 6;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, text, style);
  c.line(kMarginPt, c.y + 1, kMarginPt + kContentWidthPt, c.y + 1, 0.6, 0.3);
  c.y += 5;
}

void drawTitle(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  const ReportSettings& s = in.settings;
  if (!s.institution.empty())
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, s.institution, {12, true, Align::Center});
  std::string sub = s.department;
  if (!s.address.empty()) sub += (sub.empty() ? "" : " · ") + s.address;
  if (!sub.empty())
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, sub, {8.5, false, Align::Center, 0.3});
  c.y += 6;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, L.title, {16, true, Align::Center});
  c.y += 2;
  std::string joints;
  for (const ReportExam& x : in.exams)
    joints += (joints.empty() ? "" : ", ") + sideJointLabel(in.lang, x.exam.side, x.exam.joint);
  c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                std::string(L.exam) + " " + examIds(in) + " · " + joints + " · " + L.generated +
                    " " + dateOf(in.generated_at),
                {8.5, false, Align::Center, 0.3});
  c.y += 4;
  c.line(kMarginPt, c.y, kMarginPt + kContentWidthPt, c.y, 1.2, 0);
  c.y += 8;
}

void drawRunningHeader(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  c.text(kMarginPt, c.y, kContentWidthPt,
         std::string(L.title) + " · " + L.subject + " " + in.subject.id + " · " + L.exam + " " +
             examIds(in),
         {8, false, Align::Left, 0.35});
  c.y += 14;
  c.line(kMarginPt, c.y, kMarginPt + kContentWidthPt, c.y, 0.5, 0.5);
  c.y += 8;
}

void drawFooter(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  const double y = kA4HeightPt - kMarginPt + 4;
  c.line(kMarginPt, y - 4, kMarginPt + kContentWidthPt, y - 4, 0.4, 0.6);
  c.text(kMarginPt, y, kContentWidthPt * 0.8,
         "romscope " + in.software_version + " · " + L.data_hash + " " +
             in.data_sha256.substr(0, 16) + "…",
         {7, false, Align::Left, 0.4});
  c.text(kMarginPt, y, kContentWidthPt, std::string(L.page) + " " + std::to_string(c.page()),
         {7, false, Align::Right, 0.4});
}

void drawIdentity(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  const SubjectRecord& s = in.subject;
  const ExamRecord* first = in.exams.empty() ? nullptr : &in.exams.front().exam;
  const double h = keyValueColumns(
      c, c.y,
      {{{L.subject_id, s.id},
        {L.name, s.name.value_or("")},
        {L.sex, s.sex ? sexLabel(in.lang, *s.sex) : ""},
        {L.birth_year, s.birth_year ? std::to_string(*s.birth_year) : ""}},
       {{L.exam, examIds(in)},
        {L.exam_date, first ? dateOf(first->started_at) : ""},
        {L.examiner, examinerOf(in)}},
       {{L.device, first ? deviceLabel(in.lang, first->device.model) : ""},
        {L.serial, first ? first->device.serial : ""},
        {L.firmware, first ? first->device.firmware : ""},
        {L.software, "romscope " + (first ? first->software_version : in.software_version)}}});
  c.y += h + 4;
}

void drawExamHeading(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  const ExamRecord& e = x.exam;
  std::string protocol = e.protocol == Protocol::Bilateral ? L.bilateral : L.unilateral;
  if (e.protocol == Protocol::Bilateral)
    protocol += std::string(": ") + L.injured_side + " " + sideLabel(in.lang, e.side) + ", " +
                L.contralateral_side + " " + sideLabel(in.lang, otherSide(e.side));
  c.need(300);  // a joint's section starts on a page with room for its table and chart
  c.y += 8;
  c.fillRect(kMarginPt, c.y, kContentWidthPt, 20, 0.16, 0.32, 0.52);
  const std::string joint = sideJointLabel(in.lang, e.side, e.joint);
  c.text(kMarginPt + 6, c.y + 3.5, kContentWidthPt - 12,
         joint + " · " + L.exam + " " + std::to_string(e.id) + " · " + dateOf(e.started_at),
         {11, true, Align::Left, 1.0});
  c.y += 24;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                std::string(L.protocol) + ": " + protocol + " · " + L.examiner + ": " +
                    examinerOf(in, e) + " · " + L.device + ": " +
                    deviceLabel(in.lang, e.device.model) + " " + e.device.serial,
                {8.5, false, Align::Left, 0.25});
  if (!e.notes.empty())
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.notes) + ": " + e.notes, {8.5});
  c.y += 2;
}

void drawMethod(Canvas& c, const ReportInput& in, const ReportExam& x) {
  heading(c, labels(in.lang).method, 40);
  for (const std::string& line : x.method) {
    c.need(14);
    c.y += c.text(kMarginPt + 8, c.y, kContentWidthPt - 8, "• " + line, {8.5}) + 1;
  }
}

void drawAudit(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  heading(c, L.audit, 50);
  const TextStyle mono{7.5, false, Align::Left, 0.1};
  for (const ReportExam& x : in.exams) {
    const std::string exam = std::string(L.exam) + " " + std::to_string(x.exam.id);
    if (x.exam.recordings.empty())
      c.y += c.text(kMarginPt, c.y, kContentWidthPt, exam + ": " + L.no_recording, {8.5}) + 2;
    for (const RecordingRef& r : x.exam.recordings) {
      c.need(24);
      c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                    exam + ", " + L.recording + ": " + r.path + " (" + std::to_string(r.frames) +
                        " " + L.frames + ")",
                    {8.5});
      c.y += c.text(kMarginPt + 8, c.y, kContentWidthPt - 8, "SHA-256 " + r.sha256, mono) + 3;
    }
  }
  c.need(30);
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.data_hash) + ":", {8.5, true});
  c.y += c.text(kMarginPt + 8, c.y, kContentWidthPt - 8, in.data_sha256, mono);
  if (!in.signer_fingerprint.empty()) {
    c.need(36);
    c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                  std::string(L.digital_signature) + ": " + in.signer_subject, {8.5});
    c.y +=
        c.text(kMarginPt + 8, c.y, kContentWidthPt - 8, "SHA-256 " + in.signer_fingerprint, mono);
  }
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, L.verify_hint, {7.5, false, Align::Left, 0.35});
  c.y += 4;
}

void drawSignatures(Canvas& c, const ReportInput& in) {
  const ReportLabels& L = labels(in.lang);
  heading(c, L.signatures, 70);
  const double w = kContentWidthPt / 3;
  const std::string names[3] = {examinerOf(in), in.settings.reviewer, ""};
  const char* roles[3] = {L.signature_examiner, L.signature_reviewer, L.signature_date};
  c.y += 34;
  for (int k = 0; k < 3; ++k) {
    const double x = kMarginPt + k * w;
    c.line(x + 4, c.y, x + w - 12, c.y, 0.6, 0);
    c.text(x + 4, c.y + 3, w - 16,
           std::string(roles[k]) + (names[k].empty() ? "" : ": " + names[k]),
           {8, false, Align::Left, 0.3});
  }
  c.y += 20;
}

}  // namespace romscope::report
