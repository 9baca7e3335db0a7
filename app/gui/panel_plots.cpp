// Plots: live strip charts of all three angles from the session's ring buffers, with the neutral
// line, the ROM band, the normal range shaded, a hover readout, pause and scroll.
#include <cstdio>
#include <string>

#include "app/gui/panels.h"
#include "core/exam/direction.h"

namespace romscope::app {

void drawPlotsPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "Plots", "###plots", kPlotsPanel, &s.show_plots);
  if (!window) return;
  plot::StripChartView& view = s.plots.plot_view;
  view.paused_text = tr("PAUSED");
  view.drawn_labels = labelLog(&s.plots.drawn_labels);
  if (ImGui::Button(view.paused ? tr("Resume") : tr("Pause")))
    plot::toggleStripChartPause(&view, ctx.now_s);
  ImGui::SameLine();
  float span = static_cast<float>(view.span_s);
  ImGui::SetNextItemWidth(160);
  if (ImGui::SliderFloat(tr("seconds shown"), &span, static_cast<float>(view.min_span_s),
                         static_cast<float>(view.max_span_s), "%.0f s"))
    view.span_s = span;
  // the hint beside the controls where it fits (it is cut at 1366×768), otherwise behind a (?)
  const char* hint = view.paused ? tr("paused: drag or scroll to move back in time")
                                 : tr("click a chart or press Space to pause");
  ImGui::SameLine();
  const bool fits = ImGui::CalcTextSize(hint).x <= ImGui::GetContentRegionAvail().x;
  if (fits)
    ui::TextDisabled("%s", hint);
  else
    helpMarker(hint);  // (its own SameLine keeps it beside the controls)

  const ExamSession& session = ctx.session;
  const float avail = ImGui::GetContentRegionAvail().y;
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float height = std::max(40.0f, (avail - 2 * spacing) / 3.0f);
  const RomCapture& rom = session.rom();
  std::string labels[3];
  for (int k = 0; k < 3; ++k) {
    plot::StripChartInput in;
    labels[k] = session.angleName(k, tr.chinese());
    const ClinicalAngle* c = session.clinical(k);
    if (c) labels[k] += "  (+ " + tr.direction(session.preset()->joint, c->positive) + ")";
    in.series.samples = &session.series(k);
    in.series.colour = plot::carrierColour(k);
    in.series.label = labels[k].c_str();
    const RomExtent& e = rom.extents()[static_cast<std::size_t>(k)];
    if (!e.empty()) in.rom = plot::ValueRange{e.min_deg, e.max_deg};
    if (c && hasNormalRange(*session.preset(), k))
      in.normal = plot::ValueRange{-c->normal.negative_deg, c->normal.positive_deg};
    char id[24];
    std::snprintf(id, sizeof id, "##chart%d", k);
    plot::drawStripChart(id, ImVec2(-1, height), in, &view, ctx.now_s);
  }
  if (view.drawn_labels != nullptr) auditDrawnLabels(*view.drawn_labels);
}

}  // namespace romscope::app
