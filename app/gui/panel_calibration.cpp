// Calibration panel: the anatomical calibration (CAL.json) in use, what it found per segment
// (the carrier's misalignment, how the anatomical frame was built), the joint centres and axes
// with their quality, and the zero the angles are read from.
#include <cstdio>
#include <cstring>
#include <memory>

#include "app/gui/panels.h"
#include "core/calibration/calibration_file.h"
#include "core/measure/calibrated.h"

namespace romscope::app {
namespace {

std::string segmentTitle(const SegmentCalibration& s, const Translator& tr) {
  std::string name;
  if (s.side) name = std::string(tr(std::string(sideName(*s.side)).c_str())) + " ";
  return name + tr(std::string(segmentName(s.segment)).c_str());
}

// A calibration refused by its residual gate, in the panel's language (the words of
// calibrationMisfitText, core/measure/calibration_fit.h).
std::string misfitText(const CalibrationMisfit& m, const Translator& tr) {
  char text[512];
  if (m.median_residual_mm > 0)
    std::snprintf(text, sizeof text,
                  tr("the calibration does not fit the carriers in view: %d of %d frames fail "
                     "its residual gate of %.1f mm (median residual %.1f mm); it was made for "
                     "other carriers or another marker set"),
                  m.misfits, m.frames, m.gate_mm, m.median_residual_mm);
  else
    std::snprintf(text, sizeof text,
                  tr("the calibration does not fit the carriers in view: its carrier layouts "
                     "match the markers seen in none of %d frames; it was made for other "
                     "carriers or another marker set"),
                  m.frames);
  return text;
}

// Why the loaded calibration does not give this joint's angles, in the panel's language: the
// usual case (a calibration of the other side, or of another joint) is said from the data.
std::string whyNotApplied(const ExamSession& session, const Calibration& cal,
                          const Translator& tr) {
  const auto& preset = session.preset();
  if (!preset || session.settings().mode != AngleMode::Isb)
    return tr("the calibration applies to ISB presets (two carriers)");
  if (const auto missing = missingSegment(cal, *preset)) {
    std::string segment;
    if (missing->side)
      segment = std::string(tr(std::string(sideName(*missing->side)).c_str())) + " ";
    segment += tr(std::string(segmentName(missing->segment)).c_str());
    return std::string(tr("the calibration has no segment this joint reads:")) + " " + segment;
  }
  if (const auto& misfit = session.calibrationRefusal()) return misfitText(*misfit, tr);
  return session.calibrationMessage();  // any other reason, as the core gives it
}

// How a centre or axis was found ("right elbow axis: sara, s6/(s4+s5) 0.0123, motion 62°, 300
// frames"), in the panel's language: the calibration file stores it in English (the CLI prints
// it so); in 中文 the item, the method and the quality's words are translated, codes and numbers
// kept.
std::string methodLine(const MethodRecord& m, const Translator& tr) {
  if (!tr.chinese()) return m.item + ": " + m.method + ", " + m.quality;
  std::string item = m.item;  // a landmark's code (EL_R, GH_R) stays as it is
  for (Side side : {Side::Right, Side::Left})
    for (Joint joint : allJoints()) {
      const std::string axis =
          std::string(sideName(side)) + " " + std::string(jointName(joint)) + " axis";
      if (m.item == axis)
        item = std::string(tr(std::string(sideName(side)).c_str())) +
               tr(std::string(jointName(joint)).c_str()) + tr("axis");
    }
  std::string method = m.method;
  if (method == "sara") method = tr("SARA functional axis");
  if (method == "score") method = tr("SCoRE functional centre");
  if (method == "pointer") method = tr("pointer");
  if (method == "landmark") method = tr("landmark");
  if (method.rfind("harrington2007", 0) == 0) method = tr("Harrington 2007 regression");
  std::string quality = m.quality;
  // longest first, so that a phrase is not broken up by a shorter one inside it
  static const char* const kPhrases[] = {"; published LOOCV error about 5 mm per axis",
                                         "given in the static trial as",
                                         "regression",
                                         "gap RMS",
                                         "spread",
                                         "motion",
                                         "frames",
                                         " over ",
                                         "(max",
                                         "max"};
  for (const char* phrase : kPhrases)
    for (std::size_t at = quality.find(phrase); at != std::string::npos;
         at = quality.find(phrase, at + 1))
      quality.replace(at, std::strlen(phrase), tr(phrase));
  return item + "\xEF\xBC\x9A" + method + "\xEF\xBC\x8C" + quality;  // full-width ： and ，
}

void loadRow(PanelContext& ctx, ExamSettings* e) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  ImGui::SetNextItemWidth(-110);
  ImGui::InputTextWithHint("##calibration", tr("calibration file (CAL.json)"),
                           s.calibration.calibration_path.data(),
                           s.calibration.calibration_path.size());
  ImGui::SameLine();
  if (ImGui::Button(tr("Load"))) {
    try {
      e->calibration = std::make_shared<const Calibration>(
          loadCalibration(s.calibration.calibration_path.data()));
      e->calibration_path = s.calibration.calibration_path.data();
      s.calibration.calibration_message.clear();
    } catch (const std::exception& ex) {
      s.calibration.calibration_message = ex.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button(tr("Clear"))) {
    e->calibration.reset();
    e->calibration_path.clear();
    s.calibration.calibration_message.clear();
  }
}

void segmentTable(const Calibration& cal, const Translator& tr) {
  if (!ImGui::BeginTable("##segments", 3,
                         ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
    return;
  ImGui::TableSetupColumn(tr("segment"));
  ImGui::TableSetupColumn(tr("carrier"));
  ImGui::TableSetupColumn(tr("misalignment"));
  ui::TableHeadersRow();
  for (const auto& seg : cal.segments) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ui::TextUnformatted(segmentTitle(seg, tr).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", seg.method.c_str());
    ImGui::TableNextColumn();
    ui::TextUnformatted(tr(seg.carrier.c_str()));  // the built-in carriers' names translated
    ImGui::TableNextColumn();
    // a large misalignment is normal: the calibration removes it; it tells the technician how
    // the carrier sits
    ui::Text("%.1f\xC2\xB0", seg.misalignment_deg);
  }
  ImGui::EndTable();
}

}  // namespace

void drawCalibrationPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const PanelWindow window(ctx, "Calibration", "###calibration", kCalibrationPanel,
                           &s.show_calibration);
  if (!window) return;
  const Translator& tr = ctx.tr;
  ExamSession& session = ctx.session;
  ExamSettings e = session.settings();
  const bool had = e.calibration != nullptr;
  const bool zero_before = e.anatomical_zero;
  loadRow(ctx, &e);
  if (!s.calibration.calibration_message.empty())
    ui::TextWrapped("%s", s.calibration.calibration_message.c_str());
  if (e.calibration) {
    const Calibration& cal = *e.calibration;
    // first, so that it shows without scrolling when the panel is short (1366×768)
    if (session.calibrated())
      ui::TextColored(ImVec4(0.4f, 0.85f, 0.4f, 1), "%s",
                      tr("angles: anatomical (ISB), calibrated"));
    else
      ui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "%s: %s", tr("not applied"),
                      whyNotApplied(session, cal, tr).c_str());
    if (cal.static_seconds > 0)  // from a static trial
      ui::Text("%s %.1f s, %s %.2f mm, %s %.2f mm", tr("static"), cal.static_seconds,
               tr("residual"), cal.static_residual_mm, tr("gate"), cal.gate_residual_mm);
    else  // with the pointer
      ui::Text("%s, %s %.2f mm", tr("pointer landmarks"), tr("gate"), cal.gate_residual_mm);
    segmentTable(cal, tr);
    for (const auto& m : cal.methods) ui::TextWrapped("%s", methodLine(m, tr).c_str());
    ui::TextUnformatted(tr("zero"));
    ImGui::SameLine();
    if (ImGui::RadioButton(tr("anatomical"), e.anatomical_zero)) e.anatomical_zero = true;
    ImGui::SameLine();
    if (ImGui::RadioButton(tr("static pose"), !e.anatomical_zero)) e.anatomical_zero = false;
  } else {
    ImGui::PushTextWrapPos();
    ui::TextDisabled("%s", tr("No calibration: angles are read on the carriers' own axes, "
                              "relative to the neutral. Make one with romscope calibrate."));
    ImGui::PopTextWrapPos();
  }
  const bool live_changed = drawLiveCalibration(ctx, &e);
  if (live_changed || had != (e.calibration != nullptr) || zero_before != e.anatomical_zero ||
      (e.calibration && e.calibration_path != session.settings().calibration_path)) {
    const std::vector<CarrierDefinition> before = session.settings().carriers;
    session.apply(e);
    s.exam.auto_exam_started = false;
    // the built-in emulator's subject wears the calibrated carriers (when they changed)
    const auto& after = session.settings().carriers;
    bool same = before.size() == after.size();
    for (std::size_t i = 0; same && i < after.size(); ++i)
      same = before[i].markers_mm == after[i].markers_mm;
    if (!same && ctx.source.request().kind == SourceKind::Emulator && !s.device.pending_source)
      s.device.pending_source = ctx.source.request();
  }
}

}  // namespace romscope::app
