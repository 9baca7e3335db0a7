// Live angles: large numbers with the clinical names and signs, ± the predicted SD, and a warning
// when the decomposition nears gimbal lock.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/gui/panels.h"
#include "core/exam/plausibility.h"
#include "render/plot/palette.h"

namespace romscope::app {
namespace {

void misalignmentWarning(PanelContext& ctx) {
  const std::string line = misalignmentLine(ctx.session, ctx.tr);
  if (line.empty()) return;
  ui::TextColored(kMisalignmentColour, "%s", line.c_str());
  if (const auto f = checkRunAlignment(ctx.session.run(), *ctx.session.preset());
      f && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", misalignmentText(*f).c_str());
}

}  // namespace

// Carrier-relative angles whose undriven angle swings over the trial while the driven one sweeps
// (core/exam/plausibility.h): the carriers are probably misaligned with the anatomy.
std::string misalignmentLine(const ExamSession& session, const Translator& tr) {
  if (session.calibrated() || !session.preset()) return "";
  const auto f = checkRunAlignment(session.run(), *session.preset());
  if (!f) return "";
  std::string angle = f->angle;  // in the panel's language
  for (int k = 0; k < 3; ++k)
    if (session.preset()->angles[static_cast<std::size_t>(k)].name == f->angle)
      angle = session.angleName(k, tr.chinese());
  char range[16];
  std::snprintf(range, sizeof range, " %.0f\xC2\xB0: ", f->range_deg);
  return angle + range +
         tr("the carriers are probably misaligned with the anatomy; a calibration removes it");
}

void drawAnglesPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "Live angles", "###angles", kAnglesPanel, &s.show_angles);
  if (!window) return;
  const ExamSession& session = ctx.session;
  const AngleFrame& a = session.last();
  const bool ready = session.neutralState() == NeutralState::Ready;
  ui::TextDisabled("%s · %s · %s %.1f s", presetTitle(session.isbPreset(), tr).c_str(),
                   session.sequence().name().c_str(), tr("t ="), session.timeS());
  if (ImGui::BeginTable("angles", 2, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.25f);
    for (int k = 0; k < 3; ++k) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const ClinicalAngle* c = session.clinical(k);
      ImGui::PushStyleColor(ImGuiCol_Text, plot::carrierColour(k));
      ui::TextUnformatted(session.angleName(k, tr.chinese()).c_str());
      ImGui::PopStyleColor();
      if (c) {
        const Joint joint = session.preset()->joint;  // c is this preset's angle
        ui::TextDisabled("+ %s  \xE2\x88\x92 %s", tr.direction(joint, c->positive).c_str(),
                         tr.direction(joint, c->negative).c_str());
      }
      ImGui::TableNextColumn();
      ImGui::PushFont(ctx.fonts.large);
      ui::TextUnformatted(a.valid ? formatDeg(a.clinical_deg[k]).c_str() : "\xE2\x80\x94");
      ImGui::PopFont();
      if (a.valid) {
        ImGui::SameLine();
        if (std::isfinite(a.sd_deg[k]))
          ui::TextDisabled("\xC2\xB1%.2f\xC2\xB0", a.sd_deg[k]);
        else
          ui::TextDisabled("\xC2\xB1 \xE2\x88\x9E");
      }
    }
    ImGui::EndTable();
  }
  if (!ready) {
    ui::TextColored(ImVec4(0.95f, 0.8f, 0.3f, 1), "%s",
                    tr("Capture the neutral pose first (Exam panel)"));
  } else if (!a.valid) {
    ui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s (%s %d, %s %d)",
                    tr("No angle: a carrier has fewer than 3 markers"), tr("distal"),
                    a.visible_distal, tr("proximal"), a.visible_proximal);
  } else if (a.gimbal_lock) {
    ui::TextColored(ImVec4(1, 0.35f, 0.25f, 1), "%s",
                    tr("Gimbal lock: the first and third angles are not separable"));
  } else if (a.gimbal_margin_deg < 15.0) {
    ui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%s %.1f\xC2\xB0", tr("Near gimbal lock: margin"),
                    a.gimbal_margin_deg);
  } else {
    ui::TextDisabled("%s %.0f\xC2\xB0 · %s %.2f / %.2f mm", tr("gimbal margin"),
                     a.gimbal_margin_deg, tr("fit residual"), a.residual_distal_mm,
                     a.residual_proximal_mm);
  }
  misalignmentWarning(ctx);
}

}  // namespace romscope::app
