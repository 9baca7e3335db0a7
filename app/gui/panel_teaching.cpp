// Teaching: the same rotation decomposed in two of the 12 sequences side by side, and what the
// 3D scene shows (neutral ghost, the axes gizmo on the moving segment, the ROM arc, the first
// sequence as three gimbal rings on the joint).
#include <cstdio>

#include "app/gui/humanoid_view.h"
#include "app/gui/panels.h"
#include "core/geometry/euler.h"

namespace romscope::app {
namespace {

void sequenceCombo(const char* id, int* index) {
  const auto& all = allEulerSequences();
  ImGui::SetNextItemWidth(70);
  if (ImGui::BeginCombo(id, all[static_cast<std::size_t>(*index)].name().c_str())) {
    for (int i = 0; i < 12; ++i)
      if (ImGui::Selectable(all[static_cast<std::size_t>(i)].name().c_str(), i == *index))
        *index = i;
    ImGui::EndCombo();
  }
}

void decomposition(const PanelContext& ctx, int index) {
  const EulerSequence& seq = allEulerSequences()[static_cast<std::size_t>(index)];
  const auto& r = ctx.session.jointRotation();
  if (!r) {
    ImGui::TextDisabled("\xE2\x80\x94");
    return;
  }
  // decompose what the preset decomposes (mirrored on the left), so both columns compare
  const EulerAngles a = decomposeEuler(presetRotation(ctx.session.isbPreset(), *r), seq);
  const Eigen::Vector3d d = a.deg();
  for (int k = 0; k < 3; ++k)
    ImGui::Text("%c  %s", "XYZ"[seq.axes[static_cast<std::size_t>(k)]], formatDeg(d[k]).c_str());
  const double margin_deg = a.singularity_margin_rad * 57.29577951308232;
  if (a.gimbal_lock)
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", ctx.tr("gimbal lock"));
  else if (margin_deg < 15)
    ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%s %.0f\xC2\xB0", ctx.tr("margin"), margin_deg);
}

}  // namespace

void drawTeachingPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const PanelWindow window(ctx, "Teaching", "###teaching", kTeachingPanel, &s.show_teaching);
  if (!window) return;
  ImGui::Checkbox(ctx.tr("ghost"), &s.teaching.show_ghost);
  ImGui::SameLine();
  ImGui::Checkbox(ctx.tr("axes"), &s.teaching.show_gizmo);
  ImGui::SameLine();
  ImGui::Checkbox(ctx.tr("ROM arc"), &s.teaching.show_arc);
  ImGui::SameLine();
  ImGui::Checkbox(ctx.tr("gimbal rings"), &ctx.humanoid.show_gimbal);
  helpMarker(ctx.tr("Slow motion: replay a recording at 0.1× to 0.5× (Recording panel)"));
  if (const auto& g = ctx.humanoid.gimbal(); g && g->near_lock)
    ImGui::TextColored(g->locked ? ImVec4(1, 0.3f, 0.25f, 1) : ImVec4(1, 0.75f, 0.3f, 1),
                       "%s %.0f\xC2\xB0", ctx.tr("the middle ring aligns: gimbal lock within"),
                       g->margin_deg);
  if (ImGui::BeginTable("teach", 2,
                        ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableNextColumn();
    sequenceCombo("##first", &s.teaching.teach_first);
    decomposition(ctx, s.teaching.teach_first);
    ImGui::TableNextColumn();
    sequenceCombo("##second", &s.teaching.teach_second);
    decomposition(ctx, s.teaching.teach_second);
    ImGui::EndTable();
  }
}

}  // namespace romscope::app
