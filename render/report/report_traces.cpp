// The angle–time plot of each trial: the three clinical angles over the trial's time, drawn from
// the trace's min/max buckets (so each plot reaches exactly the extremes the table reports),
// with each measured direction's reading marked where it was reached.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/exam/direction.h"
#include "core/exam/trial_trace.h"
#include "render/report/report_sections.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

constexpr double kPlotH = 112, kGap = 14, kLegendH = 14;
constexpr double kPlotW = (kContentWidthPt - kGap) / 2;
constexpr double kColor[3][3] = {{0.12, 0.40, 0.72}, {0.90, 0.45, 0.05}, {0.15, 0.58, 0.20}};

struct Box {
  double x0, y0, w, h;  // the axes' area
  double t_max_s, lo_deg, hi_deg;
  double x(double t_s) const { return x0 + w * std::clamp(t_s / t_max_s, 0.0, 1.0); }
  double y(double deg) const {
    return y0 + h * (1 - std::clamp((deg - lo_deg) / (hi_deg - lo_deg), 0.0, 1.0));
  }
};

// The range of all three angles over every trace of the exam, widened to whole 30° steps that
// include 0: one y-scale for all of a joint's plots, so the right and the left side (and the
// active and the passive trials) compare at a glance.
void valueRange(const std::vector<const TrialTrace*>& traces, double* lo, double* hi) {
  double a = 0, b = 0;
  for (const TrialTrace* t : traces)
    for (const TraceBucket& k : t->buckets)
      for (std::size_t i = 0; i < 3; ++i)
        if (k.lo_cdeg[i] != TraceBucket::kNone) {
          a = std::min(a, k.lo_cdeg[i] / 100.0);
          b = std::max(b, k.hi_cdeg[i] / 100.0);
        }
  *lo = 30 * std::floor(a / 30 - 1e-9);
  *hi = 30 * std::ceil(b / 30 + 1e-9);
  if (*hi - *lo < 60) *hi = *lo + 60;
}

double tickStep(double span_s) {
  for (double step : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0})
    if (span_s / step <= 8) return step;
  return 1200;
}

void drawAxes(Canvas& c, const Box& b, const ReportLabels& L) {
  for (double deg = b.lo_deg; deg <= b.hi_deg + 1e-9; deg += 30) {
    c.line(b.x0, b.y(deg), b.x0 + b.w, b.y(deg), deg == 0 ? 0.6 : 0.3, deg == 0 ? 0.45 : 0.82);
    c.text(b.x0 - 30, b.y(deg) - 4, 27, formatDeg(deg, 0) + "°", {6, false, Align::Right, 0.4});
  }
  const double step = tickStep(b.t_max_s);
  for (double t = 0; t <= b.t_max_s + 1e-9; t += step) {
    c.line(b.x(t), b.y0 + b.h, b.x(t), b.y0 + b.h + 2, 0.4, 0.4);
    c.text(b.x(t) - 15, b.y0 + b.h + 2, 30, formatDeg(t, 0), {6, false, Align::Center, 0.4});
  }
  c.text(b.x0 + b.w + 3, b.y0 + b.h + 2, 20, L.seconds, {6, false, Align::Left, 0.4});
  c.line(b.x0, b.y0, b.x0, b.y0 + b.h, 0.5, 0.3);
  c.line(b.x0, b.y0 + b.h, b.x0 + b.w, b.y0 + b.h, 0.5, 0.3);
}

// One angle as its least and its greatest value per column of about half a point: the
// buckets are merged where they are finer than the page, so a long trial stays small.
void drawSeries(Canvas& c, const Box& b, const TrialTrace& t, std::size_t angle) {
  cairo_t* cr = c.cr();
  cairo_save(cr);
  cairo_set_source_rgb(cr, kColor[angle][0], kColor[angle][1], kColor[angle][2]);
  cairo_set_line_width(cr, 0.8);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double column_s = b.t_max_s / (b.w * 2);
  for (int pass = 0; pass < 2; ++pass) {  // the greatest values, then the least
    bool open = false;
    std::size_t i = 0;
    while (i < t.buckets.size()) {
      const double start_s = t.buckets[i].t_ms / 1000.0;
      std::int32_t value = TraceBucket::kNone;
      for (; i < t.buckets.size() && t.buckets[i].t_ms / 1000.0 < start_s + column_s; ++i) {
        const std::int32_t v =
            pass == 0 ? t.buckets[i].hi_cdeg[angle] : t.buckets[i].lo_cdeg[angle];
        if (v == TraceBucket::kNone) continue;
        value = value == TraceBucket::kNone ? v
                : pass == 0                 ? std::max(value, v)
                                            : std::min(value, v);
      }
      if (value == TraceBucket::kNone) {  // a gap: the line stops
        open = false;
        continue;
      }
      const double px = b.x(start_s + t.bucket_ms / 2000.0), py = b.y(value / 100.0);
      if (open)
        cairo_line_to(cr, px, py);
      else
        cairo_move_to(cr, px, py);
      open = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// Each measured direction of the trial at the bucket where its reading was reached.
void markReadings(Canvas& c, const Box& b, const ReportInput& in, const ReportExam& x,
                  const TrialTrace& t, const JointPreset& preset) {
  for (const Measurement& m : x.exam.measurements) {
    if (!traceCovers(t, m) || m.rom_deg <= 0) continue;
    const auto d = findDirection(preset, m.direction);
    if (!d || d->angle < 0 || d->angle > 2) continue;
    const auto k = static_cast<std::size_t>(d->angle);
    const bool up = d->plane_angle >= 0 || d->sign > 0;
    const auto target = static_cast<std::int32_t>(std::lround((up ? m.max_deg : m.min_deg) * 100));
    const TraceBucket* at = nullptr;
    for (const TraceBucket& q : t.buckets) {
      const std::int32_t v = up ? q.hi_cdeg[k] : q.lo_cdeg[k];
      if (v == TraceBucket::kNone) continue;
      if (!at || std::abs(v - target) < std::abs((up ? at->hi_cdeg[k] : at->lo_cdeg[k]) - target))
        at = &q;
    }
    if (!at) continue;
    const double px = b.x(at->t_ms / 1000.0 + t.bucket_ms / 2000.0), py = b.y(target / 100.0);
    cairo_t* cr = c.cr();
    cairo_save(cr);
    cairo_set_source_rgb(cr, kColor[k][0], kColor[k][1], kColor[k][2]);
    cairo_new_path(cr);  // the text drawn before leaves a current point: no line from it
    cairo_arc(cr, px, py, 1.8, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_restore(cr);
    const std::string label =
        directionLabel(in.lang, x.exam.joint, m.direction) + " " + formatDeg(m.rom_deg) + "°";
    // beside the dot, on the side with room for it
    const bool left = px + 75 > b.x0 + b.w;
    c.text(left ? px - 73 : px + 3, up ? py - 9 : py + 1, 70, label,
           {6, false, left ? Align::Right : Align::Left, 0.15});
  }
}

std::string trialTitle(const ReportInput& in, const ReportExam& x, const TrialTrace& t, int n) {
  const ReportLabels& L = labels(in.lang);
  std::string number = L.trial;
  const std::size_t at = number.find("{}");
  if (at != std::string::npos)
    number.replace(at, 2, std::to_string(n));
  else
    number += " " + std::to_string(n);
  // the trial's duration as its measurements give it; the buckets round it up to their width
  double seconds = t.buckets.empty() ? 0 : (t.buckets.back().t_ms + t.bucket_ms) / 1000.0;
  for (const Measurement& m : x.exam.measurements)
    if (traceCovers(t, m)) seconds = m.duration_s;
  return sideLabel(in.lang, t.side) + " · " + (t.mode == ExamMode::Active ? L.active : L.passive) +
         " · " + number + " · " + formatDeg(seconds) + " " + L.seconds + " · " +
         dateOf(t.started_at);
}

// The clinical angles in their colours, once for all the exam's plots.
void drawLegend(Canvas& c, const ReportInput& in, const JointPreset& preset) {
  double lx = kMarginPt;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string name =
        in.lang == Language::Chinese ? preset.angles[k].name_zh : preset.angles[k].name;
    c.fillRect(lx, c.y + 4, 12, 2.5, kColor[k][0], kColor[k][1], kColor[k][2]);
    c.text(lx + 15, c.y, 150, name, {7, false, Align::Left, 0.2});
    lx += kContentWidthPt / 3;
  }
  c.y += kLegendH;
}

void drawPlot(Canvas& c, double x0, const ReportInput& in, const ReportExam& x, const TrialTrace& t,
              int n, double lo_deg, double hi_deg) {
  const JointPreset preset = jointPreset(x.exam.joint, t.side);
  c.text(x0, c.y, kPlotW, trialTitle(in, x, t, n), {7, true});
  Box b{x0 + 30, c.y + 12, kPlotW - 44, kPlotH - 30, 1, lo_deg, hi_deg};
  b.t_max_s =
      std::max(1.0, t.buckets.empty() ? 1.0 : (t.buckets.back().t_ms + t.bucket_ms) / 1000.0);
  drawAxes(c, b, labels(in.lang));
  for (std::size_t k = 0; k < 3; ++k) drawSeries(c, b, t, k);
  markReadings(c, b, in, x, t, preset);
}

}  // namespace

void drawTracePlots(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  std::vector<const TrialTrace*> traces;
  for (const TrialTrace& t : x.exam.traces) traces.push_back(&t);
  if (x.exam.measurements.empty()) return;
  heading(c, L.traces, traces.empty() ? 20 : kLegendH + kPlotH);  // with its first row of plots
  if (traces.empty()) {
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, L.traces_none, {7.5, false, Align::Left, 0.3});
    return;
  }
  // the injured (or only) side first, then active before passive, each in the order it ran
  std::stable_sort(traces.begin(), traces.end(), [&](const TrialTrace* a, const TrialTrace* b) {
    if (a->side != b->side) return a->side == x.exam.side;
    return a->mode == ExamMode::Active && b->mode != ExamMode::Active;
  });
  drawLegend(c, in, jointPreset(x.exam.joint, x.exam.side));
  std::vector<int> numbers;  // trial n of its side and mode
  for (std::size_t i = 0; i < traces.size(); ++i) {
    int n = 1;
    for (std::size_t j = 0; j < i; ++j)
      if (traces[j]->side == traces[i]->side && traces[j]->mode == traces[i]->mode) ++n;
    numbers.push_back(n);
  }
  double lo_deg = -30, hi_deg = 30;
  valueRange(traces, &lo_deg, &hi_deg);
  for (std::size_t i = 0; i < traces.size(); i += 2) {
    c.need(kPlotH);
    drawPlot(c, kMarginPt, in, x, *traces[i], numbers[i], lo_deg, hi_deg);
    if (i + 1 < traces.size())
      drawPlot(c, kMarginPt + kPlotW + kGap, in, x, *traces[i + 1], numbers[i + 1], lo_deg, hi_deg);
    c.y += kPlotH;
  }
}

}  // namespace romscope::report
