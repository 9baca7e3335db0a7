// Exam: joint, side, single or two-carrier mode, sequence, carriers; neutral capture with its
// stillness progress; start and stop; the ROM table against the normal ranges.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>

#include "app/gui/panels.h"
#include "core/exam/direction.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"

namespace romscope::app {

namespace {

void rebuildWith(PanelContext& ctx, ExamSettings e, bool subject_changed) {
  ctx.session.apply(std::move(e));
  // the built-in emulator's subject follows the exam: it performs the chosen joint and wears
  // the chosen carriers
  if (subject_changed && ctx.source.request().kind == SourceKind::Emulator) {
    SourceRequest r = ctx.source.request();
    const ExamSettings& s = ctx.session.settings();
    r.joint = s.joint;
    r.side = s.side;
    r.carriers = s.carriers;
    r.proximal = s.proximal;
    r.distal = s.distal;
    ctx.state.device.pending_source = r;
  }
}

// A trial refused because this side's earlier trials were measured with another calibration.
void calibrationRefusal(const ExamSession& session, const Translator& tr) {
  if (session.trialRefusal().empty() || session.examRunning()) return;
  const auto& before = session.trialCalibration(session.settings().side);
  ui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1), "%s",
                  tr("Not started: this side's trials so far used another calibration"));
  helpMarker(
      tr("One side's ROM is read in one frame. Load that calibration again, or start a "
         "new exam (Subject panel)."));
  if (!before) return;
  ui::Text("%s %s", tr("earlier trials:"),
           before->empty() ? tr("no calibration") : (before->sha256.substr(0, 16) + "…").c_str());
}

void romTable(PanelContext& ctx) {
  const Translator& tr = ctx.tr;
  const RomCapture& rom = ctx.session.rom();
  if (!ImGui::BeginTable(
          "rom", 4,
          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  // the numeric columns as wide as their widest text can be, the motion's name takes the rest;
  // where that leaves a name's longest word no room (1280x720 in English: "pronation"), the
  // numbers take two lines, broken after their " / "
  const Joint joint = ctx.session.isbPreset().joint;  // the exam's joint, in either mode
  std::string names[3];
  float name_w = ui::widestWordWidth(tr("motion"));
  for (int k = 0; k < 3; ++k) {
    const ClinicalAngle* a = ctx.session.clinical(k);
    names[k] = a ? tr.direction(joint, a->positive) : ctx.session.angleName(k, tr.chinese());
    name_w = std::max(name_w, ui::widestWordWidth(names[k].c_str()));
  }
  const char* degrees =
      "\xE2\x88\x92"
      "188\xC2\xB0 / +188\xC2\xB0";
  const char* numbers =
      "\xE2\x88\x92"
      "188 / +188";
  const ImGuiStyle& style = ImGui::GetStyle();
  const float cell = 2.0f * style.CellPadding.x + 1.0f;  // each column's padding and border
  const float whole = ImGui::CalcTextSize(degrees).x + 2.0f * ImGui::CalcTextSize(numbers).x;
  const bool two_lines = name_w + whole + 4.0f * cell > ImGui::GetContentRegionAvail().x;
  const auto width = [&](const char* widest, const char* header) {
    const char* first_line_end = std::strstr(widest, " / ") + 2;  // "−188° /"
    const float text =
        two_lines ? ImGui::CalcTextSize(widest, first_line_end).x : ImGui::CalcTextSize(widest).x;
    return std::max(text, ImGui::CalcTextSize(header).x);  // a header takes one line
  };
  ImGui::TableSetupColumn(tr("motion"), ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn(tr("min / max"), ImGuiTableColumnFlags_WidthFixed,
                          width(degrees, tr("min / max")));
  ImGui::TableSetupColumn(tr("normal"), ImGuiTableColumnFlags_WidthFixed,
                          width(numbers, tr("normal")));
  // the percentages without their % signs: the column's header says it
  ImGui::TableSetupColumn("%", ImGuiTableColumnFlags_WidthFixed, width(numbers, "%"));
  ui::TableHeadersRow();
  for (int k = 0; k < 3; ++k) {
    const RomExtent& e = rom.extents()[static_cast<std::size_t>(k)];
    const ClinicalAngle* a = ctx.session.clinical(k);
    const bool has_normal = a && ctx.session.preset() && hasNormalRange(*ctx.session.preset(), k);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string name = ctx.session.angleName(k, tr.chinese());
    ui::TextUnformatted(names[k].c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", name.c_str(), tr("% of normal"));
    ImGui::TableNextColumn();
    if (e.empty()) {
      ui::TextDisabled("\xE2\x80\x94");
    } else {
      ui::Text("%s / %s", formatDeg(e.min_deg, 0).c_str(), formatDeg(e.max_deg, 0).c_str());
    }
    ImGui::TableNextColumn();
    if (has_normal) {
      // signed as the min / max column: an extension limit of 0 reads +0°, not −0
      ui::Text("%s / %s", formatDeg(-a->normal.negative_deg, 0).c_str(),
               formatDeg(a->normal.positive_deg, 0).c_str());
      if (ImGui::IsItemHovered() && !a->normal.source.empty())
        ImGui::SetTooltip("%s: %s \xE2\x88\x92 / %s +\n%s", tr("normal range"),
                          tr.direction(joint, a->negative).c_str(),
                          tr.direction(joint, a->positive).c_str(), a->normal.source.c_str());
    } else {
      ui::TextDisabled("\xE2\x80\x94");
    }
    ImGui::TableNextColumn();
    if (has_normal && !e.empty()) {
      // a direction not yet exercised (under 2°: noise around neutral) shows no percentage
      constexpr double kExercisedDeg = 2.0;
      const double pos = e.max_deg > kExercisedDeg ? percentOfNormal(*a, e.max_deg) : NAN;
      const double neg = e.min_deg < -kExercisedDeg ? percentOfNormal(*a, e.min_deg) : NAN;
      char buf[64] = "";
      if (std::isfinite(neg)) std::snprintf(buf, sizeof buf, "\xE2\x88\x92%.0f", neg);
      if (std::isfinite(pos))
        std::snprintf(buf + std::strlen(buf), sizeof buf - std::strlen(buf), "%s+%.0f",
                      buf[0] ? " / " : "", pos);
      const bool low = (std::isfinite(pos) && pos < 75) || (std::isfinite(neg) && neg < 75);
      if (low)
        ui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1), "%s", buf[0] ? buf : "\xE2\x80\x94");
      else
        ui::TextUnformatted(buf[0] ? buf : "\xE2\x80\x94");
    }
  }
  ImGui::EndTable();
}

// The settings being edited this frame and what the edit touched.
struct SettingsEdit {
  ExamSettings e;
  bool changed = false;
  bool subject = false;  // the subject's exam changes too (joint, side, carriers)
};

void jointAndSide(PanelContext& ctx, SettingsEdit& edit) {
  const Translator& tr = ctx.tr;
  ExamSettings& e = edit.e;
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  const auto& joints = allJoints();
  int joint = 0;
  for (int i = 0; i < 8; ++i)
    if (joints[static_cast<std::size_t>(i)] == e.joint) joint = i;
  if (ImGui::BeginCombo(tr("joint"), tr(std::string(jointName(e.joint)).c_str()))) {
    for (int i = 0; i < 8; ++i) {
      const std::string name(jointName(joints[static_cast<std::size_t>(i)]));
      if (ImGui::Selectable(tr(name.c_str()), i == joint)) {
        e.joint = joints[static_cast<std::size_t>(i)];
        edit.changed = edit.subject = true;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::PopItemWidth();
  ImGui::SameLine();
  int side = e.side == Side::Left ? 1 : 0;
  bool side_changed = ImGui::RadioButton(tr("right"), &side, 0);
  ImGui::SameLine();
  side_changed |= ImGui::RadioButton(tr("left"), &side, 1);
  if (side_changed) {
    e.side = side == 1 ? Side::Left : Side::Right;
    edit.changed = edit.subject = true;
  }
}

// two carriers (ISB) or one (paper); the sequence: the joint's preset or any of the 12
void modeAndSequence(PanelContext& ctx, SettingsEdit& edit) {
  const Translator& tr = ctx.tr;
  ExamSettings& e = edit.e;
  const char* modes[] = {tr("two carriers (ISB)"), tr("single carrier (paper)")};
  int mode = e.two_carrier && e.mode == AngleMode::Isb ? 0 : 1;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##mode", &mode, modes, 2)) {
    e.two_carrier = mode == 0;
    e.mode = mode == 0 ? AngleMode::Isb : AngleMode::Paper;
    e.custom_sequence.reset();
    edit.changed = true;
  }
  std::string current = e.custom_sequence
                            ? e.custom_sequence->name()
                            : tr(e.mode == AngleMode::Isb ? "ISB preset" : "paper Z-Y-X");
  if (!e.custom_sequence) current += " (" + ctx.session.sequence().name() + ")";
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::BeginCombo("##sequence", current.c_str())) return;
  if (ImGui::Selectable(tr("ISB preset"), !e.custom_sequence && e.mode == AngleMode::Isb)) {
    e.custom_sequence.reset();
    e.mode = AngleMode::Isb;
    edit.changed = true;
  }
  if (ImGui::Selectable(tr("paper Z-Y-X"), !e.custom_sequence && e.mode == AngleMode::Paper)) {
    e.custom_sequence.reset();
    e.mode = AngleMode::Paper;
    e.two_carrier = false;
    edit.changed = true;
  }
  for (const auto& seq : allEulerSequences()) {
    const std::string name = seq.name();
    if (ImGui::Selectable(name.c_str(), e.custom_sequence && e.custom_sequence->name() == name)) {
      e.custom_sequence = seq;
      edit.changed = true;
    }
  }
  ImGui::EndCombo();
}

void carrierCombo(PanelContext& ctx, SettingsEdit& edit, const char* label, const char* id,
                  int* index) {
  const auto& carriers = edit.e.carriers;
  const int n = static_cast<int>(carriers.size());
  // the built-in carriers' names ("distal", "proximal") in the interface's language
  const char* preview =
      n > 0 ? ctx.tr(carriers[static_cast<std::size_t>(*index)].name.c_str()) : "";
  ImGui::AlignTextToFramePadding();
  ui::TextUnformatted(label);
  ImGui::SameLine(ImGui::GetFontSize() * 4.5f);
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::BeginCombo(id, preview)) return;
  for (int i = 0; i < n; ++i)
    if (ImGui::Selectable(ctx.tr(carriers[static_cast<std::size_t>(i)].name.c_str()),
                          i == *index)) {
      *index = i;
      edit.changed = edit.subject = true;
    }
  ImGui::EndCombo();
}

// The carriers file named in the panel, loaded; its message (or why not) shown under it.
void loadCarriers(PanelContext& ctx, SettingsEdit& edit) {
  PanelState& s = ctx.state;
  const std::string path = s.exam.carriers_path.data();
  try {
    auto defs = loadCarriersJson(path);
    if (defs.empty()) throw InputError(path, "no carriers");
    if (defs.size() > static_cast<std::size_t>(kMaxCarriers))
      throw InputError(path, std::to_string(defs.size()) + " carriers; at most " +
                                 std::to_string(kMaxCarriers) + " can be labeled at once");
    edit.e.carriers = std::move(defs);
    edit.e.proximal = 0;
    edit.e.distal = edit.e.carriers.size() > 1 ? 1 : 0;
    s.exam.carriers_message =
        std::to_string(edit.e.carriers.size()) + " " + ctx.tr("carriers loaded");
    edit.changed = edit.subject = true;
  } catch (const std::exception& ex) {
    s.exam.carriers_message = ex.what();
  }
}

// carriers: which is distal and proximal, and a definitions file
void carrierChoice(PanelContext& ctx, SettingsEdit& edit) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  carrierCombo(ctx, edit, tr("distal"), "##distal", &edit.e.distal);
  if (edit.e.two_carrier) carrierCombo(ctx, edit, tr("proximal"), "##proximal", &edit.e.proximal);
  ImGui::SetNextItemWidth(-60);
  ImGui::InputTextWithHint("##carriers", tr("carriers JSON file"), s.exam.carriers_path.data(),
                           s.exam.carriers_path.size());
  ImGui::SameLine();
  if (ImGui::Button(tr("Load"))) loadCarriers(ctx, edit);
  if (!s.exam.carriers_message.empty()) ui::TextWrapped("%s", s.exam.carriers_message.c_str());
}

void neutralProgress(PanelContext& ctx) {
  const Translator& tr = ctx.tr;
  ExamSession& session = ctx.session;
  if (ImGui::Button(tr("Capture neutral"))) session.captureNeutral();
  ImGui::SameLine();
  char overlay[96];
  switch (session.neutralState()) {
    case NeutralState::None:
      std::snprintf(overlay, sizeof overlay, "%s", tr("no neutral yet"));
      break;
    case NeutralState::Capturing:
      std::snprintf(overlay, sizeof overlay, "%s %.1f\xC2\xB0", tr("hold still · motion"),
                    session.neutralMotionDeg());
      break;
    case NeutralState::Ready:
      std::snprintf(overlay, sizeof overlay, "%s %.2f\xC2\xB0", tr("neutral ready · stillness"),
                    session.neutralStillnessDeg());
      break;
  }
  ImGui::ProgressBar(static_cast<float>(session.neutralProgress()), ImVec2(-1, 0), overlay);
}

void examControls(PanelContext& ctx) {
  const Translator& tr = ctx.tr;
  ExamSession& session = ctx.session;
  ImGui::BeginDisabled(session.neutralState() != NeutralState::Ready);
  if (!session.examRunning()) {
    if (ImGui::Button(tr("Start exam"))) session.startExam();
  } else if (ImGui::Button(tr("Stop exam"))) {
    session.stopExam();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Checkbox(tr("automatic"), &ctx.state.exam.auto_exam);
  helpMarker(tr("Capture the neutral pose and start the exam as soon as frames arrive"));
  if (session.examRunning()) {  // (SameLine only here: the table below starts a line of its own)
    ImGui::SameLine();
    ui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1), "\xE2\x97\x8F %s", tr("measuring"));
  }
}

}  // namespace

void drawExamPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const PanelWindow window(ctx, "Exam", "###exam", kExamPanel, &s.show_exam);
  if (!window) return;
  ExamSession& session = ctx.session;
  SettingsEdit edit{session.settings()};
  jointAndSide(ctx, edit);
  modeAndSequence(ctx, edit);
  carrierChoice(ctx, edit);
  if (edit.changed) {
    rebuildWith(ctx, edit.e, edit.subject);
    s.exam.auto_exam_started = false;
  }
  if (session.preset() && !session.preset()->note.empty()) {
    ImGui::PushTextWrapPos();
    ui::TextColored(ImVec4(0.9f, 0.8f, 0.4f, 1), "%s", ctx.tr(session.preset()->note.c_str()));
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  neutralProgress(ctx);
  examControls(ctx);
  calibrationRefusal(session, ctx.tr);
  romTable(ctx);
}

}  // namespace romscope::app
