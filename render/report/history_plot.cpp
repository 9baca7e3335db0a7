#include "render/report/history_plot.h"

#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "core/exam/direction.h"
#include "core/io/input_error.h"

namespace romscope::report {
namespace {

constexpr int kWidth = 1100, kHeight = 620;
constexpr double kLeft = 70, kRight = 260, kTop = 60, kBottom = 80;  // plot margins, px

struct Series {
  std::string label;
  double normal_deg = 0;
  bool passive = false;
  std::vector<std::pair<int, const HistoryPoint*>> points;  // session index, point
};

// Colour-blind-safe (Okabe–Ito) colours, one per direction.
void setColour(cairo_t* cr, int k, double alpha = 1.0) {
  static const double c[8][3] = {{0.0, 0.45, 0.70},  {0.84, 0.37, 0.0},  {0.0, 0.62, 0.45},
                                 {0.80, 0.47, 0.65}, {0.34, 0.71, 0.91}, {0.90, 0.62, 0.0},
                                 {0.2, 0.2, 0.2},    {0.6, 0.6, 0.0}};
  const auto& rgb = c[k % 8];
  cairo_set_source_rgba(cr, rgb[0], rgb[1], rgb[2], alpha);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

std::vector<Series> seriesOf(const JointPreset& preset, const std::vector<HistoryPoint>& points,
                             std::vector<std::string>* sessions) {
  std::map<std::int64_t, int> session_of;
  for (const auto& p : points)
    if (!session_of.count(p.exam)) {
      session_of[p.exam] = static_cast<int>(sessions->size());
      sessions->push_back(p.started_at.substr(0, 10));
    }
  std::vector<Series> out;
  std::map<std::string, std::size_t> index;
  for (const auto& p : points) {
    const std::string key = p.direction + (p.mode == ExamMode::Passive ? " (passive)" : "");
    if (!index.count(key)) {
      Series s;
      s.label = key;
      s.passive = p.mode == ExamMode::Passive;
      if (const auto d = findDirection(preset, p.direction)) {
        s.normal_deg = d->normal_deg;
        s.label = d->name + (s.passive ? " (passive)" : "");
      }
      index[key] = out.size();
      out.push_back(s);
    }
    out[index[key]].points.emplace_back(session_of[p.exam], &p);
  }
  return out;
}

void drawAxes(cairo_t* cr, const std::vector<std::string>& sessions, double y_max, double plot_w,
              double plot_h) {
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  cairo_set_line_width(cr, 1);
  const double step = y_max > 120 ? 30 : y_max > 60 ? 20 : 10;
  for (double v = 0; v <= y_max + 1e-9; v += step) {
    const double y = kTop + plot_h * (1 - v / y_max);
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, kLeft + plot_w, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, kLeft - 8, y + 4, std::to_string(static_cast<int>(v)) + "°", 12, 1.0);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  }
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  const int n = static_cast<int>(sessions.size());
  const int label_every = std::max(1, n / 10);
  for (int k = 0; k < n; k += label_every) {
    const double x = kLeft + (n == 1 ? plot_w / 2 : plot_w * k / (n - 1));
    text(cr, x, kTop + plot_h + 20, sessions[static_cast<std::size_t>(k)], 12, 0.5);
  }
  text(cr, kLeft + plot_w / 2, kTop + plot_h + 50, "session (date of the exam)", 13, 0.5);
  cairo_rectangle(cr, kLeft, kTop, plot_w, plot_h);
  cairo_stroke(cr);
}

}  // namespace

void writeHistoryPlot(const std::string& png_path, const std::string& subject,
                      const JointPreset& preset, const std::vector<HistoryPoint>& points) {
  std::vector<std::string> sessions;
  const std::vector<Series> series = seriesOf(preset, points, &sessions);
  double y_max = 30;
  for (const auto& s : series) {
    y_max = std::max(y_max, s.normal_deg);
    for (const auto& [i, p] : s.points) y_max = std::max(y_max, p->rom_deg + p->sd_deg * 2);
  }
  y_max = std::ceil(y_max * 1.1 / 10) * 10;

  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, kLeft, 32, subject + ", " + preset.name + ": ROM per direction over sessions", 18);
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  drawAxes(cr, sessions, y_max, plot_w, plot_h);
  if (points.empty()) {
    text(cr, kLeft + plot_w / 2, kTop + plot_h / 2, "no exams of this joint and side", 16, 0.5);
  }
  const int n = static_cast<int>(sessions.size());
  const auto xOf = [&](int k) { return kLeft + (n == 1 ? plot_w / 2 : plot_w * k / (n - 1)); };
  const auto yOf = [&](double v) {
    return kTop + plot_h * (1 - std::clamp(v, 0.0, y_max) / y_max);
  };
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Series& line = series[s];
    const int colour = static_cast<int>(s);
    if (line.normal_deg > 0) {  // the normal range as a dashed reference
      const double dash[] = {6, 4};
      cairo_set_dash(cr, dash, 2, 0);
      setColour(cr, colour, 0.5);
      cairo_move_to(cr, kLeft, yOf(line.normal_deg));
      cairo_line_to(cr, kLeft + plot_w, yOf(line.normal_deg));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    setColour(cr, colour);
    cairo_set_line_width(cr, 2);
    for (std::size_t k = 0; k < line.points.size(); ++k) {
      const double x = xOf(line.points[k].first), y = yOf(line.points[k].second->rom_deg);
      k == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    for (const auto& [k, p] : line.points) {  // each session's best, with ±2 SD
      cairo_arc(cr, xOf(k), yOf(p->rom_deg), 4, 0, 2 * M_PI);
      cairo_fill(cr);
      cairo_move_to(cr, xOf(k), yOf(p->rom_deg - 2 * p->sd_deg));
      cairo_line_to(cr, xOf(k), yOf(p->rom_deg + 2 * p->sd_deg));
      cairo_stroke(cr);
    }
    const double ly = kTop + 10 + 22.0 * static_cast<double>(s);
    cairo_rectangle(cr, kLeft + plot_w + 16, ly - 9, 18, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, kLeft + plot_w + 42, ly, line.label, 13);
  }
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  text(cr, kLeft + plot_w + 16, kTop + plot_h - 6, "dashed: normal range", 12);
  if (cairo_surface_write_to_png(surface.get(), png_path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw InputError(png_path, "cannot write the PNG");
}

}  // namespace romscope::report
