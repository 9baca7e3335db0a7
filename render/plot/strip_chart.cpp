#include "render/plot/strip_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui_internal.h>  // SetItemUsingMouseWheel: keep the wheel from scrolling the panel

#include "core/io/angle_text.h"

namespace romscope::plot {
namespace {

constexpr float kLeftMargin = 44.0f;  // y tick labels
constexpr float kRightMargin = 6.0f;
constexpr float kTopMargin = 4.0f;
constexpr double kMinAutoExtent = 10.0;  // degrees: a still joint does not zoom onto noise

struct Column {
  long index = 0;
  PlotPoint min, max;
  int min_seq = 0, max_seq = 0, count = 0;
};

// Linear map value → screen y over the plot rect.
struct YMap {
  float top, bottom;
  double lo, hi;
  float operator()(double v) const {
    return bottom - static_cast<float>((v - lo) / (hi - lo)) * (bottom - top);
  }
};

void addDashedHorizontal(ImDrawList* dl, float x0, float x1, float y, ImU32 colour) {
  constexpr float kDash = 6.0f, kGap = 4.0f;
  for (float x = x0; x < x1; x += kDash + kGap) {
    dl->AddLine({x, y}, {std::min(x + kDash, x1), y}, colour, 1.0f);
  }
}

void addRightAlignedText(ImDrawList* dl, const LabelLog& log, float right_x, float y, ImU32 colour,
                         const char* text) {
  const ImVec2 sz = ImGui::CalcTextSize(text);
  addLabel(dl, log, {right_x - sz.x, y}, colour, text);
}

// Keeps the paused right edge inside the data held (and never past now).
void clampScroll(StripChartView* view, const TimeSeries* samples, double now_s) {
  view->span_s = std::clamp(view->span_s, view->min_span_s, view->max_span_s);
  if (!view->paused) return;
  view->paused_right_s = std::min(view->paused_right_s, now_s);
  if (samples && !samples->empty()) {  // an empty chart does not hold back its neighbours
    const double earliest = std::min(now_s, samples->oldest().time_s + view->span_s);
    view->paused_right_s = std::max(view->paused_right_s, earliest);
  }
}

void handleInput(ImGuiID chart_id, bool pressed, float plot_width, const TimeSeries* samples,
                 StripChartView* view, double now_s) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  if (pressed && view->drag_chart != chart_id) toggleStripChartPause(view, now_s);
  if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    if (!view->paused) toggleStripChartPause(view, now_s);
    view->drag_chart = chart_id;
    view->paused_right_s -= io.MouseDelta.x / plot_width * view->span_s;
  } else if (!active && view->drag_chart == chart_id) {
    view->drag_chart = 0;
  }
  if (hovered) {
    ImGui::SetItemUsingMouseWheel();
    if (io.MouseWheel != 0.0f) {
      if (io.KeyCtrl) {
        view->span_s *= std::pow(0.85, static_cast<double>(io.MouseWheel));
      } else if (view->paused) {
        view->paused_right_s -= io.MouseWheel * 0.1 * view->span_s;  // wheel up = back in time
      }
    }
  }
  const int frame = ImGui::GetFrameCount();
  const int space = ImGui::GetKeyIndex(ImGuiKey_Space);
  if (view->space_frame != frame && space >= 0 && !io.WantTextInput &&
      ImGui::IsKeyPressed(space, false) &&
      ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) {
    view->space_frame = frame;  // the three charts of a panel toggle once
    toggleStripChartPause(view, now_s);
  }
  clampScroll(view, samples, now_s);
}

void drawSeries(ImDrawList* dl, const std::vector<PlotPoint>& points, float x0, const YMap& y,
                ImU32 colour, std::vector<ImVec2>* run) {
  auto flush = [&] {
    if (run->size() >= 2) {
      dl->AddPolyline(run->data(), static_cast<int>(run->size()), colour, ImDrawFlags_None, 1.5f);
    } else if (run->size() == 1) {
      dl->AddCircleFilled(run->front(), 1.5f, colour, 6);  // an isolated valid sample
    }
    run->clear();
  };
  run->clear();
  for (const PlotPoint& p : points) {
    if (std::isnan(p.value)) {
      flush();
    } else {
      run->push_back({x0 + p.x_px, y(p.value)});
    }
  }
  flush();
}

void formatValue(char* buf, std::size_t n, double v, int decimals, const char* unit) {
  if (std::isfinite(v)) {
    std::snprintf(buf, n, "%s%s", numberText(v, decimals).c_str(), unit);  // never "-0.0"
  } else {
    std::snprintf(buf, n, "--");
  }
}

// The chart's plot rectangle and the time window it shows.
struct ChartArea {
  float font = 0;
  ImVec2 p0, p1;  // the plot rectangle, inside the tick-label margins
  LabelLog log;   // where the chart's texts are recorded (nowhere unless the view asks)
  float width = 0;
  double now_s = 0, t_left = 0, t_right = 0, span_s = 1;
  float x(double t) const { return p0.x + static_cast<float>((t - t_left) / span_s) * width; }
};

// The y range: the view's fixed one, or fitted to the data (with the neutral, the ROM and, when
// asked, the normal limits) and kept in ImGui's storage so it changes with hysteresis.
ValueRange chartYRange(const StripChartInput& in, const StripChartView& view, ValueRange data) {
  if (view.y_mode != YRangeMode::Auto) return view.fixed_y;
  auto include = [&data](double v) {
    data.min = std::min(data.min, v);
    data.max = std::max(data.max, v);
  };
  if (data.max >= data.min) {  // only around real data: an empty chart keeps its last range
    if (in.neutral) include(*in.neutral);
    if (in.rom) include(in.rom->min), include(in.rom->max);
    if (in.normal && view.auto_includes_normal) include(in.normal->min), include(in.normal->max);
  }
  ImGuiStorage* storage = ImGui::GetStateStorage();
  const ImGuiID lo_key = ImGui::GetID("##y_lo"), hi_key = ImGui::GetID("##y_hi");
  const ValueRange stored{storage->GetFloat(lo_key, 0.0f), storage->GetFloat(hi_key, 0.0f)};
  const ValueRange y_range = autoYRange(stored, data, kMinAutoExtent);
  storage->SetFloat(lo_key, static_cast<float>(y_range.min));
  storage->SetFloat(hi_key, static_cast<float>(y_range.max));
  return y_range;
}

void drawNormalBand(ImDrawList* dl, const ChartArea& a, const YMap& y, const StripChartInput& in) {
  dl->PushClipRect(a.p0, a.p1, true);
  if (in.normal) {
    const float ya = y(in.normal->max), yb = y(in.normal->min);
    dl->AddRectFilled({a.p0.x, ya}, {a.p1.x, yb}, kNormalRangeFill);
    addDashedHorizontal(dl, a.p0.x, a.p1.x, ya, kNormalRangeLine);
    addDashedHorizontal(dl, a.p0.x, a.p1.x, yb, kNormalRangeLine);
  }
  dl->PopClipRect();
}

// Value grid with its tick labels, time grid labelled in seconds relative to now.
void drawGrid(ImDrawList* dl, const ChartArea& a, const YMap& y, ValueRange y_range) {
  char buf[64];
  const double y_step = niceTickStep((y_range.max - y_range.min) * 28.0 / (a.p1.y - a.p0.y));
  for (double v = std::ceil(y_range.min / y_step) * y_step; v <= y_range.max + 1e-9; v += y_step) {
    const float py = y(v);
    dl->AddLine({a.p0.x, py}, {a.p1.x, py}, kGridLine);
    // the sum of steps can land a hair below zero: numberText shows it as "0"
    std::snprintf(buf, sizeof buf, "%s", numberText(v, y_step >= 1 ? 0 : 1).c_str());
    // the top tick's value stays inside the chart's rect (it reached into the row above)
    const float label_y = std::max(py - 0.5f * a.font, a.p0.y - kTopMargin);
    addRightAlignedText(dl, a.log, a.p0.x - 4.0f, label_y, kAxisText, buf);
  }
  const double t_step = niceTickStep(a.span_s * 90.0 / a.width);
  for (double r = std::ceil((a.t_left - a.now_s) / t_step) * t_step;
       r <= a.t_right - a.now_s + 1e-9; r += t_step) {
    const float px = a.x(a.now_s + r);
    dl->AddLine({px, a.p0.y}, {px, a.p1.y}, kGridLine);
    std::snprintf(buf, sizeof buf, "%g s", std::abs(r) < 1e-9 ? 0.0 : r);
    const float w = ImGui::CalcTextSize(buf).x;
    addLabel(dl, a.log, {std::clamp(px - 0.5f * w, a.p0.x, a.p1.x - w), a.p1.y + 2.0f}, kAxisText,
             buf);
  }
}

// The ROM reached as a translucent band with thin edges, and the neutral line (clipped by the
// caller).
void drawRomBand(ImDrawList* dl, const ChartArea& a, const YMap& y, const StripChartInput& in) {
  if (in.rom) {
    const float ya = y(in.rom->max), yb = y(in.rom->min);
    dl->AddRectFilled({a.p0.x, ya}, {a.p1.x, yb}, withAlpha(in.series.colour, 34));
    dl->AddLine({a.p0.x, ya}, {a.p1.x, ya}, withAlpha(in.series.colour, 150));
    dl->AddLine({a.p0.x, yb}, {a.p1.x, yb}, withAlpha(in.series.colour, 150));
  }
  if (in.neutral)
    dl->AddLine({a.p0.x, y(*in.neutral)}, {a.p1.x, y(*in.neutral)}, kNeutralLine, 1.0f);
}

// ROM labels at the right, the legend with the newest value at the top left, the paused mark.
void drawLabels(ImDrawList* dl, const ChartArea& a, const YMap& y, const StripChartInput& in,
                const char* paused) {
  char buf[64];
  if (in.rom) {
    // above the maximum's line and below the minimum's, kept inside the plot where a line
    // lies at its edge (the maximum's value was drawn over the chart above)
    const auto inside = [&](float label_y) {
      return std::clamp(label_y, a.p0.y + 1.0f, std::max(a.p0.y + 1.0f, a.p1.y - a.font - 1.0f));
    };
    formatValue(buf, sizeof buf, in.rom->max, in.decimals, in.series.unit);
    addRightAlignedText(dl, a.log, a.p1.x - 3.0f, inside(y(in.rom->max) - a.font - 1.0f),
                        in.series.colour, buf);
    formatValue(buf, sizeof buf, in.rom->min, in.decimals, in.series.unit);
    addRightAlignedText(dl, a.log, a.p1.x - 3.0f, inside(y(in.rom->min) + 1.0f), in.series.colour,
                        buf);
  }
  const TimeSeries* samples = in.series.samples;
  const double newest = samples && !samples->empty() ? samples->newest().value : NAN;
  formatValue(buf, sizeof buf, newest, in.decimals, in.series.unit);
  const ImVec2 legend{a.p0.x + 6.0f, a.p0.y + 3.0f};
  dl->AddRectFilled(legend, {legend.x + 10.0f, legend.y + a.font - 2.0f}, in.series.colour);
  addLabel(dl, a.log, {legend.x + 14.0f, legend.y - 1.0f}, kAxisText, in.series.label);
  const float label_w = ImGui::CalcTextSize(in.series.label).x;
  addLabel(dl, a.log, {legend.x + 22.0f + label_w, legend.y - 1.0f}, in.series.colour, buf);
  if (paused != nullptr) {
    std::snprintf(buf, sizeof buf, "%s  %.1f s", paused, a.t_right - a.now_s);
    addRightAlignedText(dl, a.log, a.p1.x - 4.0f, a.p0.y + 3.0f, kWarningRed, buf);
  }
}

// The sample nearest the mouse time, within the gap that breaks the line (or two pixels).
StripChartHover hoverAt(const StripChartInput& in, const ChartArea& a, float mouse_x) {
  StripChartHover h;
  h.time_s = a.t_left + (mouse_x - a.p0.x) / a.width * a.span_s;
  const TimeSeries* samples = in.series.samples;
  if (samples && !samples->empty()) {
    const TimedSample& s = (*samples)[samples->nearest(h.time_s)];
    const double tolerance = std::max(in.max_gap_s, 2.0 * a.span_s / a.width);
    if (std::abs(s.time_s - h.time_s) <= tolerance && std::isfinite(s.value)) {
      h.sample_time_s = s.time_s;
      h.value = s.value;
      h.has_sample = true;
    }
  }
  return h;
}

void hoverTooltip(const StripChartInput& in, const StripChartHover& h, double now_s) {
  char buf[64];
  ImGui::BeginTooltip();
  ImGui::TextUnformatted(in.series.label);
  if (h.has_sample) {
    formatValue(buf, sizeof buf, h.value, in.decimals, in.series.unit);
    ImGui::TextUnformatted(buf);
  } else {
    ImGui::TextUnformatted("no valid sample");
  }
  const double t = h.has_sample ? h.sample_time_s : h.time_s;
  ImGui::Text("t %.2f s (%.1f s)", t, t - now_s);
  ImGui::EndTooltip();
}

// Hover readout on the chart under the mouse; the other charts of the view draw a faint linked
// cursor.
void drawHover(ImDrawList* dl, const ChartArea& a, const YMap& y, const StripChartInput& in,
               ImGuiID chart_id, bool hovered, StripChartView* view) {
  const int frame = ImGui::GetFrameCount();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (hovered && mouse.x >= a.p0.x && mouse.x <= a.p1.x) {
    StripChartHover& h = view->hover;
    h = hoverAt(in, a, mouse.x);
    h.frame = frame;
    h.chart = chart_id;
    dl->AddLine({mouse.x, a.p0.y}, {mouse.x, a.p1.y}, kCursorLine);
    if (h.has_sample) dl->AddCircle({a.x(h.sample_time_s), y(h.value)}, 4.0f, kCursorLine);
    hoverTooltip(in, h, a.now_s);
  } else if (view->hover.frame >= frame - 1 && view->hover.chart != chart_id &&
             view->hover.time_s >= a.t_left && view->hover.time_s <= a.t_right) {
    const float px = a.x(view->hover.time_s);
    dl->AddLine({px, a.p0.y}, {px, a.p1.y}, withAlpha(kCursorLine, 70));
  }
}

}  // namespace

void toggleStripChartPause(StripChartView* view, double now_s) {
  view->paused = !view->paused;
  if (view->paused) view->paused_right_s = now_s;
}

bool stripChartHovered(const StripChartView& view) {
  return view.hover.frame == ImGui::GetFrameCount();
}

ValueRange decimateMinMax(const TimeSeries& series, double t_left, double t_right, float width_px,
                          int columns, double max_gap_s, std::vector<PlotPoint>* out) {
  out->clear();
  ValueRange visible{HUGE_VAL, -HUGE_VAL};
  if (series.empty() || !(t_right > t_left) || columns <= 0 || !(width_px > 0)) return visible;
  std::size_t begin = series.lowerBound(t_left);
  if (begin > 0) --begin;  // one sample before, so the line reaches the left edge
  std::size_t end = series.lowerBound(t_right);
  while (end < series.size() && series.time(end) <= t_right) ++end;
  if (end < series.size()) ++end;  // and one after

  const double px_per_s = width_px / (t_right - t_left);
  const double columns_per_px = columns / static_cast<double>(width_px);
  Column col;
  bool open = false;
  auto flush = [&] {
    if (!open) return;
    open = false;
    if (col.count == 1 || col.min_seq == col.max_seq) {
      out->push_back(col.min);
    } else if (col.min_seq < col.max_seq) {
      out->push_back(col.min);
      out->push_back(col.max);
    } else {
      out->push_back(col.max);
      out->push_back(col.min);
    }
  };
  auto lineBreak = [&](float x) {
    flush();
    if (!out->empty() && !std::isnan(out->back().value)) out->push_back({x, NAN});
  };

  double prev_t = NAN;
  for (std::size_t i = begin; i < end; ++i) {
    const TimedSample& s = series[i];
    const float x = static_cast<float>((s.time_s - t_left) * px_per_s);
    if (!std::isfinite(s.value)) {
      lineBreak(x);
      prev_t = NAN;
      continue;
    }
    if (s.time_s - prev_t > max_gap_s) lineBreak(x);  // false while prev_t is NaN
    prev_t = s.time_s;
    if (s.time_s >= t_left && s.time_s <= t_right) {
      visible.min = std::min(visible.min, s.value);
      visible.max = std::max(visible.max, s.value);
    }
    const PlotPoint p{x, static_cast<float>(s.value)};
    const long index = static_cast<long>(std::floor(x * columns_per_px));
    if (open && index == col.index) {
      ++col.count;
      if (p.value < col.min.value) col.min = p, col.min_seq = col.count;
      if (p.value > col.max.value) col.max = p, col.max_seq = col.count;
    } else {
      flush();
      open = true;
      col = Column{index, p, p, 1, 1, 1};
    }
  }
  flush();
  if (!out->empty() && std::isnan(out->back().value)) out->pop_back();
  return visible;
}

double niceTickStep(double raw_step) {
  if (!(raw_step > 0) || !std::isfinite(raw_step)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw_step * (1 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

ValueRange autoYRange(ValueRange current, ValueRange data, double min_extent) {
  const bool have_current = current.max > current.min;
  if (!(data.max >= data.min)) return have_current ? current : ValueRange{-min_extent, min_extent};
  if (data.max - data.min < min_extent) {
    const double mid = 0.5 * (data.min + data.max);
    data = {mid - 0.5 * min_extent, mid + 0.5 * min_extent};
  }
  const double extent = data.max - data.min;
  const bool outside = !have_current || data.min < current.min || data.max > current.max;
  const bool too_large = have_current && extent < 0.4 * (current.max - current.min);
  if (!outside && !too_large) return current;
  const double pad = 0.1 * extent;
  const double step = niceTickStep((extent + 2 * pad) / 5);
  return {std::floor((data.min - pad) / step) * step, std::ceil((data.max + pad) / step) * step};
}

void drawStripChart(const char* id, ImVec2 size, const StripChartInput& in, StripChartView* view,
                    double now_s) {
  ImGui::PushID(id);
  const ImGuiID chart_id = ImGui::GetID("##chart");
  const float font = ImGui::GetFontSize();
  if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
  if (size.y <= 0) size.y = 120.0f;
  size.x = std::max(size.x, kLeftMargin + kRightMargin + 20.0f);
  size.y = std::max(size.y, font * 2 + kTopMargin + 16.0f);

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const bool pressed = ImGui::InvisibleButton("##chart", size);
  ChartArea area;
  area.font = font;
  area.p0 = {origin.x + kLeftMargin, origin.y + kTopMargin};
  area.p1 = {origin.x + size.x - kRightMargin, origin.y + size.y - font - 4.0f};
  area.width = area.p1.x - area.p0.x;
  if (view->drawn_labels != nullptr) {  // the chart's rect, as far as the window shows it
    const ImVec2 clip_min = ImGui::GetWindowDrawList()->GetClipRectMin();
    const ImVec2 clip_max = ImGui::GetWindowDrawList()->GetClipRectMax();
    area.log = {
        view->drawn_labels, ImVec2(std::max(origin.x, clip_min.x), std::max(origin.y, clip_min.y)),
        ImVec2(std::min(origin.x + size.x, clip_max.x), std::min(origin.y + size.y, clip_max.y))};
  }
  const TimeSeries* samples = in.series.samples;
  handleInput(chart_id, pressed, area.width, samples, view, now_s);
  const bool hovered = ImGui::IsItemHovered();

  area.now_s = now_s;
  area.t_right = stripChartRightEdge(*view, now_s);
  area.t_left = area.t_right - view->span_s;
  area.span_s = view->span_s;
  std::vector<PlotPoint>& points = view->scratch.points;
  ValueRange data{HUGE_VAL, -HUGE_VAL};
  if (samples) {
    const int columns = std::max(1, static_cast<int>(area.width));
    data = decimateMinMax(*samples, area.t_left, area.t_right, area.width, columns, in.max_gap_s,
                          &points);
  } else {
    points.clear();
  }
  ValueRange y_range = chartYRange(in, *view, data);
  if (!(y_range.max > y_range.min)) y_range = {y_range.min - 1, y_range.min + 1};
  const YMap y{area.p0.y, area.p1.y, y_range.min, y_range.max};

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(area.p0, area.p1, kPlotBackground);
  drawNormalBand(dl, area, y, in);
  drawGrid(dl, area, y, y_range);
  dl->PushClipRect(area.p0, area.p1, true);
  drawRomBand(dl, area, y, in);
  drawSeries(dl, points, area.p0.x, y, in.series.colour, &view->scratch.screen);
  dl->PopClipRect();
  drawLabels(dl, area, y, in, view->paused ? view->paused_text : nullptr);
  dl->AddRect(area.p0, area.p1, kPlotBorder);
  drawHover(dl, area, y, in, chart_id, hovered, view);
  ImGui::PopID();
}

}  // namespace romscope::plot
