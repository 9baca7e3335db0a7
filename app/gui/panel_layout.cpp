// Layout, menu bar and the small helpers the panels share.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <imgui_internal.h>
#include <initializer_list>
#include <string>
#include <string_view>

#include "app/gui/panels.h"
#include "core/io/angle_text.h"

namespace romscope::app {
namespace {

// A column of panels: the fixed ones take the height their content needed last frame (their
// share of the column before the first frame), the last one shown takes the rest.
struct Slot {
  int panel;
  float share;         // of the column before anything was measured
  bool whole = false;  // what the clinician reads (the Exam table, the Live angles): kept whole
};

// The highest cap such that the panels, each given min(its need, cap), fill at most the
// column: the panels that need the most share what the others leave (water-filling).
float heightCap(const std::vector<float>& needs, float column_h) {
  std::vector<float> sorted = needs;
  std::sort(sorted.begin(), sorted.end());
  float left = column_h;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const float even = left / static_cast<float>(sorted.size() - i);
    if (sorted[i] > even) return std::floor(even);
    left -= sorted[i];
  }
  return column_h;  // all fit
}

// Each shown panel's height: where the column cannot hold every panel whole, the panels kept
// whole get what they need first (if together they fit), and the others' tallest scroll inside
// themselves (their title bar stays in view) while the rest keep their whole height.
std::vector<float> columnHeights(const std::vector<Slot>& shown, const std::vector<float>& needs,
                                 float column_h) {
  float whole_h = 0;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (shown[i].whole) whole_h += needs[i];
  const bool keep_whole = whole_h <= column_h;
  std::vector<float> others;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (!(keep_whole && shown[i].whole)) others.push_back(needs[i]);
  const float cap = heightCap(others, keep_whole ? column_h - whole_h : column_h);
  std::vector<float> heights;
  for (std::size_t i = 0; i < shown.size(); ++i)
    heights.push_back(keep_whole && shown[i].whole ? needs[i] : std::min(needs[i], cap));
  return heights;
}

void stackColumn(PanelState* s, std::initializer_list<Slot> slots, float x, float y0, float w,
                 float bottom) {
  std::vector<Slot> shown;
  for (const Slot& slot : slots)
    if (!s->displaced[static_cast<std::size_t>(slot.panel)]) shown.push_back(slot);
  const float column_h = bottom - y0;
  std::vector<float> needs;
  for (const Slot& slot : shown) {
    const float needed = s->needed_h[static_cast<std::size_t>(slot.panel)];
    needs.push_back(std::round(needed > 0 ? needed : slot.share * column_h));
  }
  const std::vector<float> heights = columnHeights(shown, needs, column_h);
  float y = y0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const auto k = static_cast<std::size_t>(shown[i].panel);
    float h = heights[i];
    if (i + 1 == shown.size()) h = bottom - y;  // the last takes the rest
    s->scrolls[k] = needs[i] > h + 0.5f;
    s->rects[k] = {x, y, w, std::max(h, 1.0f)};
    y += h;
  }
}

}  // namespace

DevicePanelState::DevicePanelState() {
  std::snprintf(tcp_address.data(), tcp_address.size(), "127.0.0.1:8765");
}

RecordingPanelState::RecordingPanelState() {
  std::snprintf(record_path.data(), record_path.size(), "romscope-recording.rsrec");
  std::snprintf(replay_path.data(), replay_path.size(), "romscope-recording.rsrec");
}

CalibrationPanelState::CalibrationPanelState() {
  std::snprintf(save_calibration_path.data(), save_calibration_path.size(), "calibration.json");
}

TextAudit& textAudit() {
  static TextAudit audit;
  return audit;
}

std::string loggedText() {
  std::string text;
  text.swap(textAudit().logged);
  return text;
}

namespace {
// ImGui logs the text it renders to a buffer until the window that began the log ends (End()
// finishes and clears the log): each panel window logs its own, kept before it ends. Every
// tree node and collapsing header opens while logging, so folded sections are read too.
void beginWindowLog() {
  if (textAudit().log_all && !ImGui::GetCurrentContext()->LogEnabled) ImGui::LogToBuffer(16);
}

void keepWindowLog() {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  if (!g.LogEnabled) return;
  if (textAudit().log_all) textAudit().logged.append(g.LogBuffer.c_str()).append("\n");
  ImGui::LogFinish();
}
}  // namespace

namespace {
// The widest run of the text a line may not break inside: characters between spaces, where a
// CJK character (U+2E80 and above) ends a run (Chinese breaks between any two characters).
float widestWord(const char* text) {
  float widest = 0;
  const char* word = nullptr;
  const auto close = [&](const char* end) {
    if (word != nullptr && end > word) widest = std::max(widest, ImGui::CalcTextSize(word, end).x);
    word = nullptr;
  };
  const char* p = text;
  const char* end = text + std::strlen(text);
  while (p < end) {
    unsigned int c = 0;
    const int n = ImTextCharFromUtf8(&c, p, end);
    if (n <= 0) break;
    if (c == ' ' || c == '\n' || c >= 0x2E80) {
      close(p);
    } else if (word == nullptr) {
      word = p;
    }
    p += n;
  }
  close(end);
  return widest;
}
}  // namespace

void auditLastItem(const char* text) {
  TextAudit& audit = textAudit();
  if (!audit.recording) return;
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  if (window->SkipItems) return;
  if (audit.frame != ImGui::GetFrameCount()) {
    audit.frame = ImGui::GetFrameCount();
    audit.texts.clear();
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImVec2 clip_min = draw->GetClipRectMin(), clip_max = draw->GetClipRectMax();
  if (window->ScrollbarY && window == window->RootWindow) {
    // a panel that scrolls (the layout's choice where its column is full) shows the rest when
    // scrolled: a text above or below its visible part is reachable, not cut off; across, the
    // clip rect still holds. A child region or table that scrolls is held to its visible part.
    const float top = window->Pos.y - window->Scroll.y;
    clip_min.y = std::min(clip_min.y, top);
    clip_max.y = std::max(clip_max.y, top + window->ContentSize.y + 2.0f * window->WindowPadding.y +
                                          window->TitleBarHeight());
  }
  audit.texts.push_back({window->RootWindow->Name, text, ImGui::GetItemRectMin(),
                         ImGui::GetItemRectMax(), clip_min, clip_max, widestWord(text)});
}

std::vector<plot::DrawnLabel>* labelLog(std::vector<plot::DrawnLabel>* scratch) {
  scratch->clear();
  return textAudit().recording || textAudit().log_all ? scratch : nullptr;
}

void auditDrawnLabels(const std::vector<plot::DrawnLabel>& labels) {
  TextAudit& audit = textAudit();
  if (audit.recording) {
    if (audit.frame != ImGui::GetFrameCount()) {
      audit.frame = ImGui::GetFrameCount();
      audit.texts.clear();
    }
    const char* window = ImGui::GetCurrentWindow()->RootWindow->Name;
    for (const plot::DrawnLabel& l : labels)
      if (!l.anchored) audit.texts.push_back({window, l.text, l.min, l.max, l.fit_min, l.fit_max});
  }
  if (audit.log_all && ImGui::GetCurrentContext()->LogEnabled)
    for (const plot::DrawnLabel& l : labels) ImGui::LogText("%s\n", l.text.c_str());
}

bool fits(const DrawnText& t) {
  constexpr float kSlack = 0.5f;
  return t.min.x >= t.clip_min.x - kSlack && t.min.y >= t.clip_min.y - kSlack &&
         t.max.x <= t.clip_max.x + kSlack && t.max.y <= t.clip_max.y + kSlack &&
         t.min.x + t.widest_word <= t.clip_max.x + kSlack;  // wrapped, never cut mid-word
}

namespace ui {
namespace {
// The formatted text, in a buffer of the context's (ImGui's own Text does the same)
const char* formatted(const char* fmt, va_list args) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImFormatStringV(g.TempBuffer, sizeof g.TempBuffer, fmt, args);
  return g.TempBuffer;
}

// Text wraps at its cell's or window's edge unless the caller set a wrap of its own: a long
// line takes more lines instead of being cut off.
void show(const char* text, const char* text_end = nullptr) {
  const bool wrap = ImGui::GetCurrentWindow()->DC.TextWrapPos < 0.0f;
  if (wrap) ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text, text_end);
  if (wrap) ImGui::PopTextWrapPos();
}

void showColoured(const ImVec4& colour, const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  show(text);
  ImGui::PopStyleColor();
  auditLastItem(text);
}
}  // namespace

float widestWordWidth(const char* text) {
  return widestWord(text);
}

void TableHeadersRow() {
  ImGui::TableHeadersRow();
  TextAudit& audit = textAudit();
  ImGuiTable* table = ImGui::GetCurrentTable();
  if (!audit.recording || table == nullptr) return;
  // a header too wide for its column is drawn with an ellipsis ("moti..."): recorded as the
  // whole text against its column, so the audit sees it cut
  const float y = table->RowPosY1 + ImGui::GetStyle().CellPadding.y;
  const float h = ImGui::GetTextLineHeight();
  if (audit.frame != ImGui::GetFrameCount()) {
    audit.frame = ImGui::GetFrameCount();
    audit.texts.clear();
  }
  for (int n = 0; n < table->ColumnsCount; ++n) {
    const ImGuiTableColumn& c = table->Columns[n];
    const char* name = ImGui::TableGetColumnName(n);
    if (!c.IsVisibleX || name == nullptr || *name == '\0') continue;
    const float w = ImGui::CalcTextSize(name, nullptr, true).x;
    audit.texts.push_back({ImGui::GetCurrentWindow()->RootWindow->Name, name, ImVec2(c.WorkMinX, y),
                           ImVec2(c.WorkMinX + w, y + h), ImVec2(c.ClipRect.Min.x, y),
                           ImVec2(c.WorkMaxX, y + h), 0.0f});
  }
}

void Text(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const std::string text = formatted(fmt, args);
  va_end(args);
  show(text.c_str());
  auditLastItem(text.c_str());
}

void TextUnformatted(const char* text, const char* text_end) {
  show(text, text_end);
  if (textAudit().recording) auditLastItem(text_end ? std::string(text, text_end).c_str() : text);
}

void TextColored(const ImVec4& colour, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const std::string text = formatted(fmt, args);
  va_end(args);
  showColoured(colour, text.c_str());
}

void TextDisabled(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const std::string text = formatted(fmt, args);
  va_end(args);
  showColoured(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], text.c_str());
}

void TextWrapped(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  const std::string text = formatted(fmt, args);
  va_end(args);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  auditLastItem(text.c_str());
}
}  // namespace ui

namespace {
// One window the layout check looks at: a panel, or an overlay drawn over the 3D view on
// purpose (the view bar, presentation mode's angle band and side column).
struct ShownWindow {
  std::string name;
  ImRect rect;
  bool overlay = false;
};

std::vector<ShownWindow> shownWindows(const PanelState& state, std::vector<std::string>* out,
                                      const std::array<bool, kPanelCount>& scrolls) {
  constexpr float kSlack = 0.5f;
  std::vector<ShownWindow> shown;
  for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
    const ImGuiWindowFlags transient =
        ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup;
    if (!w->Active || w->Hidden || (w->Flags & transient) || w->IsFallbackWindow) continue;
    if (std::strcmp(w->Name, "##MainMenuBar") == 0) continue;  // above the layout's columns
    const auto panel = std::find(state.window_ids.begin(), state.window_ids.end(), w->ID);
    const bool overlay = panel == state.window_ids.end();
    shown.push_back({w->Name, w->Rect(), overlay});
    if (w->ScrollMax.x > kSlack) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s is cut off at its right (%.0f px hidden)", w->Name,
                    w->ScrollMax.x);
      out->emplace_back(buf);
    }
    // a panel scrolls only where the layout gave it less than it needs, and then shows its
    // scroll bar; an overlay never does
    const bool may_scroll = !overlay &&
                            scrolls[static_cast<std::size_t>(panel - state.window_ids.begin())] &&
                            w->ScrollbarY;
    if (w->ScrollMax.y > kSlack && !may_scroll) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s holds more than it shows (%.0f px hidden)", w->Name,
                    w->ScrollMax.y);
      out->emplace_back(buf);
    }
  }
  return shown;
}
}  // namespace

std::vector<std::string> layoutProblems(const PanelState& state, int width, int height) {
  std::vector<std::string> out;
  const ImRect display(0, 0, static_cast<float>(width), static_cast<float>(height));
  const ImRect scene(static_cast<float>(state.scene_x), static_cast<float>(state.scene_y),
                     static_cast<float>(state.scene_x + state.scene_w),
                     static_cast<float>(state.scene_y + state.scene_h));
  constexpr float kSlack = 0.5f;
  const auto overlaps = [&](const ImRect& a, const ImRect& b) {
    return a.Min.x < b.Max.x - kSlack && b.Min.x < a.Max.x - kSlack && a.Min.y < b.Max.y - kSlack &&
           b.Min.y < a.Max.y - kSlack;
  };
  const std::vector<ShownWindow> shown = shownWindows(state, &out, state.scrolls);
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const ShownWindow& a = shown[i];
    const ImRect& r = a.rect;
    if (r.Min.x < -kSlack || r.Min.y < -kSlack || r.Max.x > display.Max.x + kSlack ||
        r.Max.y > display.Max.y + kSlack)
      out.push_back(a.name + " leaves the display");
    if (!a.overlay && overlaps(r, scene)) out.push_back(a.name + " covers the 3D view");
    // no window covers another's items: panels tile, overlays float over the 3D view only
    for (std::size_t j = 0; j < i; ++j)
      if (overlaps(r, shown[j].rect)) out.push_back(a.name + " overlaps " + shown[j].name);
  }
  return out;
}

void noteDisplayedFrame(FrameRateMeter* m, std::int64_t now_ns) {
  if (m->frames_in_window == 0 && m->window_start_ns == 0) {
    m->window_start_ns = now_ns;  // the first frame opens the window; it is not counted
    return;
  }
  ++m->frames_in_window;
  const std::int64_t span = now_ns - m->window_start_ns;
  if (span < FrameRateMeter::kMinSpanNs) return;
  m->fps = static_cast<double>(m->frames_in_window) * 1e9 / static_cast<double>(span);
  m->measured = true;
  m->window_start_ns = now_ns;
  m->frames_in_window = 0;
}

std::optional<double> measuredFps(const FrameRateMeter& m) {
  if (!m.measured) return std::nullopt;
  return m.fps;
}

void layoutPanels(PanelState* s, int width, int height, bool force) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float menu = ImGui::GetFrameHeight();
  const float left = std::round(std::clamp(0.28f * w, 320.0f, 420.0f));
  const float right = std::round(std::clamp(0.32f * w, 340.0f, 480.0f));
  const float plots_h = std::round(std::clamp(0.40f * h, 220.0f, 420.0f));
  const float centre_w = std::max(1.0f, w - left - right);
  s->scene_x = static_cast<int>(left);
  s->scene_y = static_cast<int>(menu);
  s->scene_w = static_cast<int>(centre_w);
  s->scene_h = static_cast<int>(std::max(1.0f, h - menu - plots_h));
  // the right column: the live angles, then what the user opened (the calibration, the
  // store's panels) in the place of the teaching and marker panels, which come back after
  const bool store = s->show_subject || s->show_history;
  s->displaced.fill(false);
  // under 760 lines (1280×720) the marker table needs the teaching panel's room
  s->displaced[kTeachingPanel] = s->show_calibration || store || h < 760.0f;
  // the marker panel stays beside the calibration where both fit (1920×1080), else it waits
  const auto needed = [&](int k, float otherwise) {
    const float n = s->needed_h[static_cast<std::size_t>(k)];
    return n > 0 ? n : otherwise;
  };
  const float body = h - menu;
  const bool markers_fit = needed(kAnglesPanel, 0.28f * body) +
                               needed(kCalibrationPanel, 0.5f * body) +
                               needed(kMarkersPanel, 330.0f) <=
                           body;
  s->displaced[kMarkersPanel] = store || (s->show_calibration && !markers_fit);
  s->displaced[kCalibrationPanel] = !s->show_calibration;
  s->displaced[kSubjectPanel] = !s->show_subject;
  s->displaced[kHistoryPanel] = !s->show_history;
  s->relayout = s->relayout || force || s->layout_dirty;
  s->layout_dirty = false;
  stackColumn(s, {{kDevicePanel, 0.36f}, {kExamPanel, 0.47f, true}, {kRecordingPanel, 0.17f}}, 0,
              menu, left, h);
  stackColumn(s,
              {{kAnglesPanel, 0.28f, true},
               {kCalibrationPanel, 0.5f},
               {kTeachingPanel, 0.19f},
               {kSubjectPanel, 0.45f},
               {kMarkersPanel, 0.53f},
               {kHistoryPanel, 0.27f}},
              w - right, menu, right, h);
  s->rects[kPlotsPanel] = {left, h - plots_h, centre_w, plots_h};
}

void noteNeededHeight(PanelState* s, int which) {
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  const float content_top = window->Pos.y - window->Scroll.y;
  const float needed =
      std::ceil(window->DC.CursorMaxPos.y - content_top + ImGui::GetStyle().WindowPadding.y);
  float& known = s->needed_h[static_cast<std::size_t>(which)];
  if (std::abs(needed - known) >= 1.0f) {
    known = needed;
    s->layout_dirty = true;  // laid out again next frame
  }
}

PanelWindow::PanelWindow(PanelContext& ctx, const char* english_title, const char* id, int which,
                         bool* open) {
  if (!*open || ctx.state.displaced[static_cast<std::size_t>(which)]) return;
  state_ = &ctx.state;
  which_ = which;
  const PanelRect& r = ctx.state.rects[static_cast<std::size_t>(which)];
  const ImGuiCond cond = ctx.state.relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), cond);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), cond);
  const std::string title = ctx.tr.window(english_title, id);
  begun_ = true;
  // the scroll bar only where the layout gave the panel less than it needs: a bar shown while
  // the column is still being measured narrows the content, wraps it taller and keeps it so
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoCollapse |
      (ctx.state.scrolls[static_cast<std::size_t>(which)] ? 0 : ImGuiWindowFlags_NoScrollbar);
  visible_ = ImGui::Begin(title.c_str(), open, flags);
  ctx.state.window_ids[static_cast<std::size_t>(which)] = ImGui::GetCurrentWindow()->ID;
  if (visible_) beginWindowLog();
}

PanelWindow::~PanelWindow() {
  if (visible_) noteNeededHeight(state_, which_);
  if (visible_) keepWindowLog();
  if (begun_) ImGui::End();
}

void drawMenuBar(PanelContext& ctx, Translator* tr) {
  if (!ImGui::BeginMainMenuBar()) return;
  beginWindowLog();
  if (ImGui::BeginMenu(ctx.tr("View"))) {
    PanelState& s = ctx.state;
    ImGui::MenuItem(ctx.tr("Device"), nullptr, &s.show_device);
    ImGui::MenuItem(ctx.tr("Exam"), nullptr, &s.show_exam);
    ImGui::MenuItem(ctx.tr("Live angles"), nullptr, &s.show_angles);
    ImGui::MenuItem(ctx.tr("Plots"), nullptr, &s.show_plots);
    ImGui::MenuItem(ctx.tr("Markers"), nullptr, &s.show_markers);
    ImGui::MenuItem(ctx.tr("Recording"), nullptr, &s.show_recording);
    ImGui::MenuItem(ctx.tr("Teaching"), nullptr, &s.show_teaching);
    if (ImGui::MenuItem(ctx.tr("Calibration"), nullptr, &s.show_calibration)) s.layout_dirty = true;
    if (ImGui::MenuItem(ctx.tr("Subject"), nullptr, &s.show_subject)) s.layout_dirty = true;
    if (ImGui::MenuItem(ctx.tr("History"), nullptr, &s.show_history)) s.layout_dirty = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu(ctx.tr("Language"))) {
    if (ImGui::MenuItem("English", nullptr, !tr->chinese())) tr->setLanguage(Language::English);
    if (ImGui::MenuItem("简体中文", nullptr, tr->chinese(), ctx.fonts.cjk))
      tr->setLanguage(Language::Chinese);
    if (!ctx.fonts.cjk) ImGui::TextDisabled("%s", ctx.fonts.message.c_str());
    ImGui::EndMenu();
  }
  const SourceStatus& st = ctx.source.status();
  noteDisplayedFrame(&ctx.state.display_rate, steadyNowNs());
  const std::optional<double> fps = measuredFps(ctx.state.display_rate);
  char fps_text[32] = "\xE2\x80\x94";  // em dash: not measured over enough wall time yet
  if (fps) std::snprintf(fps_text, sizeof fps_text, "%.0f", *fps);
  ImGui::Separator();
  ui::TextDisabled("%s · %s · %s %.1f Hz · %s %s fps · %s %.0f ms",
                   presetTitle(ctx.session.isbPreset(), ctx.tr).c_str(),
                   stateText(ctx.tr, st.state), ctx.tr("tracker"), st.rate_hz, ctx.tr("display"),
                   fps_text, ctx.tr("latency"), ctx.state.queue_to_screen_ms);
  if (!ctx.fonts.message.empty() && ctx.tr.chinese()) {
    ImGui::Separator();
    ui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "%s", ctx.fonts.message.c_str());
  }
  keepWindowLog();
  ImGui::EndMainMenuBar();
}

std::string presetTitle(const JointPreset& preset, const Translator& tr) {
  if (!tr.chinese()) return preset.name;
  return std::string(tr(std::string(sideName(preset.side)).c_str())) +
         tr(std::string(jointName(preset.joint)).c_str());
}

std::string formatDeg(double value, int decimals) {
  return signedDegreesText(value, decimals);
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace romscope::app
