// History: the subject's ROM per direction over sessions for the joint and side on screen, the
// best trial of each session: first and latest value, the change, and the course as a line.
#include <algorithm>
#include <map>
#include <vector>

#include "app/gui/panels.h"
#include "core/exam/direction.h"

namespace romscope::app {
namespace {

struct Course {
  std::string direction;
  ExamMode mode = ExamMode::Active;
  std::vector<float> rom_deg;  // per session, oldest first
  double normal_deg = 0;
};

std::vector<Course> coursesOf(const JointPreset& preset, const std::vector<HistoryPoint>& points) {
  std::vector<Course> out;
  std::map<std::pair<std::string, int>, std::size_t> index;
  for (const auto& p : points) {  // ordered by session already
    const auto key = std::make_pair(p.direction, static_cast<int>(p.mode));
    if (!index.count(key)) {
      Course c;
      c.direction = p.direction;
      c.mode = p.mode;
      if (const auto d = findDirection(preset, p.direction)) {
        c.normal_deg = d->normal_deg;
        c.direction = d->name;
      }
      index[key] = out.size();
      out.push_back(c);
    }
    out[index[key]].rom_deg.push_back(static_cast<float>(p.rom_deg));
  }
  return out;
}

}  // namespace

void drawHistoryPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "History", "###history", kHistoryPanel, &s.show_history);
  if (!window) return;
  SubjectDesk& desk = ctx.desk;
  if (!desk.subject()) {
    ui::TextDisabled("%s", tr("choose a subject in the Subject panel"));
    return;
  }
  const ExamSettings& e = ctx.session.settings();
  const bool refresh = ImGui::Button(tr("Refresh"));
  ImGui::SameLine();
  const JointPreset preset = jointPreset(e.joint, e.side);
  ui::Text("%s, %s", desk.subject()->id.c_str(), presetTitle(preset, tr).c_str());
  const auto& points = desk.history(e.joint, e.side, refresh);
  std::size_t sessions = 0;
  {
    std::vector<std::int64_t> exams;
    for (const auto& p : points) exams.push_back(p.exam);
    std::sort(exams.begin(), exams.end());
    sessions = static_cast<std::size_t>(std::unique(exams.begin(), exams.end()) - exams.begin());
  }
  ImGui::SameLine();
  ui::TextDisabled("%zu %s", sessions, tr("sessions"));
  if (points.empty()) {
    ui::TextDisabled("%s", tr("no saved exam of this joint and side"));
    return;
  }
  if (!ImGui::BeginTable(
          "history", 6,
          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
    return;  // as tall as its rows: the panel scrolls where its column is full
  ImGui::TableSetupColumn(tr("direction"), ImGuiTableColumnFlags_WidthStretch, 1.8f);
  ImGui::TableSetupColumn(tr("mode"), ImGuiTableColumnFlags_WidthStretch, 0.9f);
  ImGui::TableSetupColumn(tr("first"), ImGuiTableColumnFlags_WidthStretch, 0.8f);
  ImGui::TableSetupColumn(tr("latest"), ImGuiTableColumnFlags_WidthStretch, 0.8f);
  ImGui::TableSetupColumn(tr("change"), ImGuiTableColumnFlags_WidthStretch, 0.8f);
  ImGui::TableSetupColumn(tr("course (dashes: normal)"), ImGuiTableColumnFlags_WidthStretch, 2.4f);
  ui::TableHeadersRow();
  for (const auto& c : coursesOf(preset, points)) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ui::TextUnformatted(tr.direction(preset.joint, c.direction).c_str());
    ImGui::TableNextColumn();
    ui::TextUnformatted(tr(std::string(examModeName(c.mode)).c_str()));
    ImGui::TableNextColumn();
    ui::Text("%.1f\xC2\xB0", c.rom_deg.front());
    ImGui::TableNextColumn();
    ui::Text("%.1f\xC2\xB0", c.rom_deg.back());
    ImGui::TableNextColumn();
    ui::TextUnformatted(formatDeg(c.rom_deg.back() - c.rom_deg.front()).c_str());
    ImGui::TableNextColumn();
    const float top = static_cast<float>(std::max(
        c.normal_deg, static_cast<double>(*std::max_element(c.rom_deg.begin(), c.rom_deg.end()))));
    const ImVec2 size(ImGui::GetContentRegionAvail().x, ImGui::GetTextLineHeight() * 1.6f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::PushID(c.direction.c_str());
    ImGui::PushID(static_cast<int>(c.mode));
    ImGui::PlotLines("##course", c.rom_deg.data(), static_cast<int>(c.rom_deg.size()), 0, nullptr,
                     0.0f, top * 1.05f, size);
    ImGui::PopID();
    ImGui::PopID();
    if (c.normal_deg > 0) {  // the normal range as a dashed line over the course
      ImDrawList* draw = ImGui::GetWindowDrawList();
      const float y = origin.y + size.y * (1.0f - static_cast<float>(c.normal_deg) / (top * 1.05f));
      for (float x = origin.x; x < origin.x + size.x; x += 8)
        draw->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4, origin.x + size.x), y),
                      IM_COL32(120, 200, 120, 200));
    }
  }
  ImGui::EndTable();
}

}  // namespace romscope::app
