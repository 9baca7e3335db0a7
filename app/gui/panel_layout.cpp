// Layout, menu bar and the small helpers the panels share.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "app/gui/panels.h"

namespace romscope::app {
namespace {

struct Rects {
  float menu, left, right, plots_h, device_h, exam_h, calibration_h, angles_h, teaching_h;
};

Rects rectsFor(int width, int height) {
  Rects r;
  r.menu = ImGui::GetFrameHeight();
  r.left = std::round(std::clamp(0.27f * static_cast<float>(width), 300.0f, 400.0f));
  r.right = std::round(std::clamp(0.32f * static_cast<float>(width), 340.0f, 480.0f));
  r.plots_h = std::round(std::clamp(0.40f * static_cast<float>(height), 220.0f, 420.0f));
  const float body = static_cast<float>(height) - r.menu;
  r.device_h = std::round(0.34f * body);  // the Recording panel below takes the rest (0.20)
  r.exam_h = std::round(0.46f * body);
  r.calibration_h = std::round(0.19f * body);  // taken from the Exam panel while shown
  r.angles_h = std::round(std::max(185.0f, 0.27f * body));
  r.teaching_h = std::round(std::max(135.0f, 0.19f * body));
  return r;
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

void layoutPanels(PanelState* s, int width, int height, bool force) {
  const Rects r = rectsFor(width, height);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float centre_w = std::max(1.0f, w - r.left - r.right);
  s->scene_x = static_cast<int>(r.left);
  s->scene_y = static_cast<int>(r.menu);
  s->scene_w = static_cast<int>(centre_w);
  s->scene_h = static_cast<int>(std::max(1.0f, h - r.menu - r.plots_h));
  s->relayout = s->relayout || force || s->layout_dirty;
  s->layout_dirty = false;
  const float cal_h = s->show_calibration ? r.calibration_h : 0.0f;
  const float exam_h = r.exam_h - cal_h;
  const float cal_y = r.menu + r.device_h + exam_h;
  const float rec_y = cal_y + cal_h;

  s->rects[kDevicePanel] = {0, r.menu, r.left, r.device_h};
  s->rects[kExamPanel] = {0, r.menu + r.device_h, r.left, exam_h};
  s->rects[kCalibrationPanel] = {0, cal_y, r.left, std::max(cal_h, 1.0f)};
  s->rects[kRecordingPanel] = {0, rec_y, r.left, h - rec_y};
  s->rects[kAnglesPanel] = {w - r.right, r.menu, r.right, r.angles_h};
  s->rects[kTeachingPanel] = {w - r.right, r.menu + r.angles_h, r.right, r.teaching_h};
  const float markers_y = r.menu + r.angles_h + r.teaching_h;
  s->rects[kMarkersPanel] = {w - r.right, markers_y, r.right, h - markers_y};
  s->rects[kPlotsPanel] = {r.left, h - r.plots_h, centre_w, r.plots_h};
  // the store's panels cover the scene (Subject) and the plots (History) while shown
  s->rects[kSubjectPanel] = {r.left, r.menu, centre_w, h - r.menu - r.plots_h};
  s->rects[kHistoryPanel] = {r.left, h - r.plots_h, centre_w, r.plots_h};
}

PanelWindow::PanelWindow(PanelContext& ctx, const char* english_title, const char* id, int which,
                         bool* open) {
  if (!*open) return;
  const PanelRect& r = ctx.state.rects[static_cast<std::size_t>(which)];
  const ImGuiCond cond = ctx.state.relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), cond);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), cond);
  const std::string title = ctx.tr.window(english_title, id);
  begun_ = true;
  visible_ = ImGui::Begin(title.c_str(), open, ImGuiWindowFlags_NoCollapse);
}

PanelWindow::~PanelWindow() {
  if (begun_) ImGui::End();
}

void drawMenuBar(PanelContext& ctx, Translator* tr) {
  if (!ImGui::BeginMainMenuBar()) return;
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
  ImGui::Separator();
  ImGui::TextDisabled("%s · %s · %s %.1f Hz · %s %.0f fps · %s %.0f ms",
                      presetTitle(ctx.session.isbPreset(), ctx.tr).c_str(),
                      stateText(ctx.tr, st.state), ctx.tr("tracker"), st.rate_hz, ctx.tr("display"),
                      ctx.state.render_fps, ctx.tr("latency"), ctx.state.queue_to_screen_ms);
  if (!ctx.fonts.message.empty() && ctx.tr.chinese()) {
    ImGui::Separator();
    ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "%s", ctx.fonts.message.c_str());
  }
  ImGui::EndMainMenuBar();
}

std::string presetTitle(const JointPreset& preset, const Translator& tr) {
  if (!tr.chinese()) return preset.name;
  return std::string(tr(std::string(sideName(preset.side)).c_str())) +
         tr(std::string(jointName(preset.joint)).c_str());
}

std::string formatDeg(double value, int decimals) {
  if (!std::isfinite(value)) return "\xE2\x80\x94";  // em dash
  char buf[32];
  // U+2212 minus reads better than a hyphen in large numbers
  std::snprintf(buf, sizeof buf, "%s%.*f\xC2\xB0", value < 0 ? "\xE2\x88\x92" : "+", decimals,
                std::abs(value));
  return buf;
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace romscope::app
