#include "render/report/exam_report.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include "core/io/input_error.h"
#include "render/report/report_canvas.h"
#include "render/report/report_sections.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

constexpr const char* kStampPrefix = "romscope-report exam=";

struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

// Pinned families (fontconfig would otherwise substitute silently): DejaVu for Latin, WenQuanYi
// Micro Hei (Debian fonts-wqy-microhei) for CJK, each the other's fallback.
const char* fontFamilies(Language lang) {
  return lang == Language::Chinese ? "WenQuanYi Micro Hei, DejaVu Sans"
                                   : "DejaVu Sans, WenQuanYi Micro Hei";
}

void setMetadata(cairo_surface_t* surface, const ReportInput& in) {
  const std::string title = std::string(labels(in.lang).title) + " — " + in.subject.id;
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
  const std::string author = !in.settings.examiner.empty() ? in.settings.examiner
                             : in.exams.empty()            ? std::string()
                                                           : in.exams.front().exam.examiner;
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_AUTHOR, author.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR,
                                 ("romscope " + in.software_version).c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, in.generated_at.c_str());
  ReportStamp stamp{{}, in.data_sha256, in.measurement_sha256};
  for (const ReportExam& x : in.exams) stamp.exam_ids.push_back(x.exam.id);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT,
                                 ("romscope exam report of subject " + in.subject.id).c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_KEYWORDS, formatStamp(stamp).c_str());
}

}  // namespace

std::string formatStamp(const ReportStamp& stamp) {
  std::string ids;
  for (std::int64_t id : stamp.exam_ids) ids += (ids.empty() ? "" : ",") + std::to_string(id);
  return kStampPrefix + ids + " data-sha256=" + stamp.data_sha256 +
         (stamp.measurement_sha256.empty() ? ""
                                           : " measurements-sha256=" + stamp.measurement_sha256);
}

std::optional<ReportStamp> findStamp(std::string_view bytes) {
  // cairo writes an ASCII Keywords entry as a literal string: (romscope-report exam=…); the
  // first one is the issued revision's (a later revision may append another Info)
  static const std::regex stamp(
      R"(romscope-report exam=([0-9]{1,18}(?:,[0-9]{1,18}){0,63}) data-sha256=([0-9a-f]{64}))"
      R"((?: measurements-sha256=([0-9a-f]{64}))?)");
  std::match_results<std::string_view::const_iterator> m;
  if (!std::regex_search(bytes.begin(), bytes.end(), m, stamp)) return std::nullopt;
  ReportStamp out;
  const std::string ids = m[1].str();
  for (std::size_t at = 0; at <= ids.size();) {
    const std::size_t comma = std::min(ids.find(',', at), ids.size());
    out.exam_ids.push_back(std::stoll(ids.substr(at, comma - at)));
    at = comma + 1;
  }
  out.data_sha256 = m[2].str();
  if (m[3].matched) out.measurement_sha256 = m[3].str();
  return out;
}

std::optional<ReportStamp> readStamp(const std::string& pdf_path) {
  std::ifstream file(pdf_path, std::ios::binary);
  if (!file) throw InputError(pdf_path, "cannot be read");
  std::stringstream ss;
  ss << file.rdbuf();
  const std::string bytes = ss.str();
  if (bytes.rfind("%PDF-", 0) != 0) throw InputError(pdf_path, "is not a PDF");
  return findStamp(bytes);
}

std::string renderExamReport(const ReportInput& in) {
  std::string bytes;
  const auto append = [](void* closure, const unsigned char* data, unsigned int n) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
    return CAIRO_STATUS_SUCCESS;
  };
  std::unique_ptr<cairo_surface_t, SurfaceFree> surface(
      cairo_pdf_surface_create_for_stream(append, &bytes, kA4WidthPt, kA4HeightPt));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw InputError("the report", std::string("cannot be drawn: ") +
                                       cairo_status_to_string(cairo_surface_status(surface.get())));
  setMetadata(surface.get(), in);
  std::unique_ptr<cairo_t, ContextFree> cr(cairo_create(surface.get()));
  Canvas canvas(cr.get(), fontFamilies(in.lang));
  canvas.on_new_page = [&in](Canvas& c) { drawRunningHeader(c, in); };
  canvas.on_page_end = [&in](Canvas& c) { drawFooter(c, in); };
  drawTitle(canvas, in);
  drawIdentity(canvas, in);
  for (const ReportExam& x : in.exams) {
    drawExamHeading(canvas, in, x);
    drawMethod(canvas, in, x);
    drawRomTable(canvas, in, x);
    drawRomChart(canvas, in, x);
    drawGrading(canvas, in, x);
    drawTrials(canvas, in, x);
    drawTracePlots(canvas, in, x);
  }
  drawAudit(canvas, in);
  drawSignatures(canvas, in);
  drawFooter(canvas, in);
  cairo_show_page(cr.get());
  cr.reset();
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw InputError("the report", std::string("cannot be drawn: ") +
                                       cairo_status_to_string(cairo_surface_status(surface.get())));
  return bytes;
}

}  // namespace romscope::report
