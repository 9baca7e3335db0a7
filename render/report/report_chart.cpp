// The ROM chart: per direction a bar of the injured side's passive ROM, the normal range as a
// frame around it and the contralateral side as a tick — the comparison an assessor reads first.
#include <algorithm>
#include <cmath>

#include "core/exam/direction.h"
#include "core/exam/protocol.h"
#include "render/report/report_sections.h"
#include "render/report/report_text.h"

namespace romscope::report {

void drawRomChart(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  const std::vector<std::string> directions = reportDirections(in, x);
  const double row_h = 15, label_w = 100, axis_w = kContentWidthPt - label_w - 40;
  heading(c, L.chart, row_h * static_cast<double>(directions.size()) + 40);
  const JointPreset preset = jointPreset(x.exam.joint, x.exam.side);
  double scale_max = 30;
  struct Bar {
    std::string label;
    std::optional<double> injured, contra;
    double normal = 0;
  };
  std::vector<Bar> bars;
  for (const std::string& slug : directions) {
    Bar b;
    b.label = directionLabel(in.lang, x.exam.joint, slug);
    const auto p = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Passive);
    const auto a = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Active);
    if (p)  // the readings of core/exam/direction.h, as the tables show them
      b.injured = storedReadingDeg(*p);
    else if (a)
      b.injured = storedReadingDeg(*a);
    if (const auto q =
            bestTrial(x.exam.measurements, otherSide(x.exam.side), slug, ExamMode::Passive))
      b.contra = storedReadingDeg(*q);
    if (const auto d = findDirection(preset, slug)) b.normal = d->normal_deg;
    scale_max = std::max({scale_max, b.normal, b.injured.value_or(0), b.contra.value_or(0)});
    bars.push_back(b);
  }
  scale_max = 30 * std::ceil(scale_max / 30);
  const double x0 = kMarginPt + label_w;
  const auto xOf = [&](double deg) {
    return x0 + axis_w * std::clamp(deg, 0.0, scale_max) / scale_max;
  };
  // the axis: a tick and a light grid line every 30°
  for (double deg = 0; deg <= scale_max + 1e-9; deg += 30) {
    c.line(xOf(deg), c.y, xOf(deg), c.y + row_h * static_cast<double>(bars.size()), 0.3, 0.8);
    c.text(xOf(deg) - 15, c.y + row_h * static_cast<double>(bars.size()) + 1, 30,
           formatDeg(deg, 0) + "°", {6.5, false, Align::Center, 0.4});
  }
  for (const Bar& b : bars) {
    c.text(kMarginPt, c.y + 2, label_w - 6, b.label, {8, false, Align::Right});
    if (b.normal > 0) {  // the normal range: a frame
      cairo_t* cr = c.cr();
      cairo_save(cr);
      cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
      cairo_set_line_width(cr, 0.6);
      cairo_rectangle(cr, xOf(0), c.y + 2, xOf(b.normal) - xOf(0), row_h - 4);
      cairo_stroke(cr);
      cairo_restore(cr);
    }
    if (b.injured) {
      const double ratio = b.normal > 0 ? *b.injured / b.normal : 1;
      const double red = ratio < 0.5 ? 0.80 : ratio < 0.9 ? 0.90 : 0.20;
      const double green = ratio < 0.5 ? 0.25 : ratio < 0.9 ? 0.60 : 0.55;
      c.fillRect(xOf(0), c.y + 4, std::max(0.8, xOf(*b.injured) - xOf(0)), row_h - 8, red, green,
                 0.30);
      c.text(xOf(*b.injured) + 3, c.y + 2.5, 40, formatDeg(*b.injured, 0) + "°",
             {7, false, Align::Left, 0.2});
    }
    if (b.contra) c.line(xOf(*b.contra), c.y + 1, xOf(*b.contra), c.y + row_h - 1, 1.6, 0.05);
    c.y += row_h;
  }
  c.y += 12;
  c.y += c.text(kMarginPt + label_w, c.y, axis_w, L.chart_legend, {7, false, Align::Left, 0.4});
}

}  // namespace romscope::report
