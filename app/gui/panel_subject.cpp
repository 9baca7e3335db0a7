// Subject: find or create the subject, the protocol (one side or both, active and passive, three
// trials each) as a checklist, the trials recorded into the exam with both sides side by side,
// and save. The store is the one the command line uses (SubjectDesk, core/records).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/gui/panels.h"
#include "core/exam/direction.h"
#include "core/exam/protocol.h"
#include "core/io/angle_text.h"

namespace romscope::app {
namespace {

void subjectFinder(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  SubjectDesk& desk = ctx.desk;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  const bool enter =
      ImGui::InputTextWithHint("##subject", tr("subject ID"), s.subject.subject_id.data(),
                               s.subject.subject_id.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button(tr("Find")) || enter) desk.find(s.subject.subject_id.data());
  ImGui::SameLine();
  if (ImGui::Button(tr("Create"))) {
    SubjectRecord r;
    r.id = s.subject.subject_id.data();
    if (s.subject.subject_name[0]) r.name = std::string(s.subject.subject_name.data());
    if (s.subject.subject_sex > 0) r.sex = s.subject.subject_sex == 1 ? 'F' : 'M';
    if (s.subject.subject_birth_year > 0) r.birth_year = s.subject.subject_birth_year;
    desk.create(r);
  }
  if (ImGui::TreeNode(tr("optional personal data"))) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    ImGui::InputText(tr("name"), s.subject.subject_name.data(), s.subject.subject_name.size());
    const char* sexes[] = {"\xE2\x80\x94", "F", "M"};
    ImGui::SetNextItemWidth(80);
    ImGui::Combo(tr("sex"), &s.subject.subject_sex, sexes, 3);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    ImGui::InputInt(tr("birth year"), &s.subject.subject_birth_year, 0);
    ImGui::TreePop();
  }
  if (const auto& subject = desk.subject()) {
    ui::Text("%s: %s", tr("subject"), subject->id.c_str());
    if (subject->name) {
      ImGui::SameLine();
      ui::TextDisabled("%s", subject->name->c_str());
    }
  }
}

void protocolChoice(PanelContext& ctx) {
  const Translator& tr = ctx.tr;
  SubjectDesk& desk = ctx.desk;
  ExamSession& session = ctx.session;
  int protocol = desk.protocol == Protocol::Bilateral ? 1 : 0;
  ImGui::BeginDisabled(desk.examId().has_value());  // fixed once the exam is saved
  if (ImGui::RadioButton(tr("one side"), &protocol, 0)) desk.protocol = Protocol::Unilateral;
  ImGui::SameLine();
  if (ImGui::RadioButton(tr("both sides (injured first)"), &protocol, 1))
    desk.protocol = Protocol::Bilateral;
  ImGui::EndDisabled();
  int mode = session.trialMode() == ExamMode::Passive ? 1 : 0;
  if (ImGui::RadioButton(tr("active"), &mode, 0)) session.setTrialMode(ExamMode::Active);
  ImGui::SameLine();
  if (ImGui::RadioButton(tr("passive"), &mode, 1)) session.setTrialMode(ExamMode::Passive);
  ImGui::SameLine();
  helpMarker(
      tr("Active: the subject moves. Passive: the examiner moves the relaxed limb "
         "(CN-2016 grades passive ROM). Start and stop the exam for each trial; the "
         "side is the Exam panel's."));
}

// Best trial per direction and mode, the injured (or only) side next to the other one.
void resultsTable(PanelContext& ctx, const ProtocolSpec& spec) {
  const Translator& tr = ctx.tr;
  const auto& measurements = ctx.session.measurements();
  const Side first = spec.side;
  const Side second = otherSide(first);
  const bool both = spec.protocol == Protocol::Bilateral;
  if (!ImGui::BeginTable(
          "results", both ? 5 : 3,
          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
    return;
  // as tall as its rows (a protocol has a dozen): the panel scrolls where its column is full,
  // never a table squeezed to a few pixels between the subject and the buttons
  ImGui::TableSetupColumn(tr("direction"), ImGuiTableColumnFlags_WidthStretch, 2.0f);
  ImGui::TableSetupColumn(tr("mode"), ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn(tr(std::string(sideName(first)).c_str()),
                          ImGuiTableColumnFlags_WidthStretch, 1.6f);
  if (both) {
    ImGui::TableSetupColumn(tr(std::string(sideName(second)).c_str()),
                            ImGuiTableColumnFlags_WidthStretch, 1.6f);
    ImGui::TableSetupColumn(tr("difference"), ImGuiTableColumnFlags_WidthStretch, 1.1f);
  }
  ui::TableHeadersRow();
  for (const auto& item : protocolChecklist(spec, measurements)) {
    if (item.side != first) continue;  // one row per direction and mode
    const auto a = bestTrial(measurements, first, item.direction.slug, item.mode);
    const auto b = bestTrial(measurements, second, item.direction.slug, item.mode);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ui::TextUnformatted(tr.direction(spec.joint, item.direction.name).c_str());
    ImGui::TableNextColumn();
    ui::TextUnformatted(tr(std::string(examModeName(item.mode)).c_str()));
    for (const auto* best : {&a, both ? &b : nullptr}) {
      if (!best) continue;
      ImGui::TableNextColumn();
      if (!*best) {
        ui::TextDisabled("\xE2\x80\x94");
        continue;
      }
      // the reading of core/exam/direction.h, as the grading below takes it
      const DirectionReading r = measurementReading(spec.joint, **best);
      ui::Text("%s\xC2\xB0%s", numberText(r.deg, 1).c_str(), r.confined ? " *" : "");  // not -0.0
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s %d, \xC2\xB1%.1f\xC2\xB0 (%s)%s%s", tr("best of trials:"),
                          (*best)->trial, (*best)->sd_deg, tr("predicted SD"),
                          r.confined ? "\n" : "",
                          r.confined ? tr("* confined to the other side of neutral") : "");
    }
    if (both) {
      ImGui::TableNextColumn();
      if (a && b)
        ui::TextUnformatted(formatDeg(storedReadingDeg(*a) - storedReadingDeg(*b)).c_str());
      else
        ui::TextDisabled("\xE2\x80\x94");
    }
  }
  ImGui::EndTable();
}

void missingLine(PanelContext& ctx, const ProtocolSpec& spec) {
  const Translator& tr = ctx.tr;
  const auto missing = protocolMissing(spec, ctx.session.measurements());
  if (missing.empty()) {
    ui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "%s", tr("protocol complete"));
    return;
  }
  int trials = 0;
  for (const auto& m : missing) trials += m.required - m.done;
  ui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1), "%s %d (%zu %s)", tr("trials still missing:"),
                  trials, missing.size(), tr("items"));
  if (ImGui::IsItemHovered()) {
    std::string list;
    for (const auto& m : missing)
      list += std::string(tr(std::string(sideName(m.side)).c_str())) + " " +
              tr.direction(spec.joint, m.direction.name) + " " +
              tr(std::string(examModeName(m.mode)).c_str()) + " " + std::to_string(m.done) + "/" +
              std::to_string(m.required) + "\n";
    ImGui::SetTooltip("%s", list.c_str());
  }
}

// Why there is no grading yet, in the panel's language: the passive trials still missing.
void notGradedTooltip(PanelContext& ctx, const ProtocolSpec& spec, const LiveGrading& g) {
  const Translator& tr = ctx.tr;
  if (g.joint_not_graded) {
    ImGui::SetTooltip("%s", tr("CN-2016 C.7 grades the shoulder, elbow, wrist, hip, knee and "
                               "ankle"));
    return;
  }
  if (g.missing.empty()) return;
  std::string list = std::string(tr("still without a passive trial:")) + "\n";
  for (const MissingPassive& m : g.missing) {
    const auto direction = findDirection(jointPreset(spec.joint, m.side), m.direction);
    list += std::string(tr(std::string(sideName(m.side)).c_str())) + " " +
            tr.direction(spec.joint, direction ? direction->name : m.direction) + "\n";
  }
  ImGui::SetTooltip("%s", list.c_str());
}

// Readings the grading marks uncertain (core/exam/plausibility.h), the reason on hover.
void uncertainLine(PanelContext& ctx, const GradeResult& r) {
  const Translator& tr = ctx.tr;
  std::string why;
  for (const DirectionGrade& d : r.injured.directions)
    if (!d.uncertain_reading.empty()) why = d.uncertain_reading;
  if (why.empty()) return;
  ui::TextColored(ImVec4(1.0f, 0.55f, 0.3f, 1), "%s",
                  tr("readings uncertain: the carriers are probably misaligned with the "
                     "anatomy (a calibration removes it)"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why.c_str());
}

// The CN-2016 grading of the trials so far, as `romscope grade --exam` will give it once saved.
void gradingLine(PanelContext& ctx, const ProtocolSpec& spec) {
  const Translator& tr = ctx.tr;
  const ExamSession& session = ctx.session;
  const LiveGrading& g = ctx.desk.grader.update(
      spec.joint, spec.side, spec.protocol, session.measurements(), session.traces(),
      session.trialCalibration(spec.side), session.trialCalibration(otherSide(spec.side)));
  if (!g.result) {
    ui::TextDisabled("%s", tr("CN-2016 C.7: not graded yet (each direction needs a passive "
                              "trial)"));
    if (ImGui::IsItemHovered()) notGradedTooltip(ctx, spec, g);
    return;
  }
  const GradeResult& r = *g.result;
  ui::Text("%s %.1f %%", tr("CN-2016 C.7 joint-function loss:"), r.injured.joint_loss_pct);
  if (r.contralateral) {
    ImGui::SameLine();
    ui::Text("\xC2\xB7 %s %.1f %% \xC2\xB7 %s %.1f %%", tr("contralateral"),
             r.contralateral->joint_loss_pct, tr("net"), r.net_loss_pct);
  }
  std::string borderline;
  const JointPreset preset = jointPreset(spec.joint, spec.side);
  for (const DirectionGrade& d : r.injured.directions) {
    if (!d.borderline) continue;
    const auto direction = findDirection(preset, d.direction);
    borderline += (borderline.empty() ? "" : ", ") +
                  tr.direction(spec.joint, direction ? direction->name : d.direction);
  }
  if (!borderline.empty()) {
    ui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1), "%s %s", tr("borderline:"), borderline.c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", tr("Within 2 predicted SD of a band edge: one degree more or less "
                                 "changes the loss (the report gives both)."));
  }
  uncertainLine(ctx, r);
  if (r.clauses.empty()) {
    ui::TextDisabled("%s", tr("no disability clause reached"));
  } else {
    const Clause& c = r.clauses.front();
    ui::Text("%s %s (%s)", tr("reaches"), c.id.c_str(),
             (tr.chinese() ? std::to_string(c.grade) + " 级" : "grade " + std::to_string(c.grade))
                 .c_str());
    if (ImGui::IsItemHovered()) {
      std::string all;
      for (const Clause& k : r.clauses)
        all += k.id + ": " + (tr.chinese() ? k.text_zh : k.text) + "\n";
      ImGui::SetTooltip("%s", all.c_str());
    }
  }
}

}  // namespace

void drawSubjectPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "Subject", "###subject", kSubjectPanel, &s.show_subject);
  if (!window) return;
  SubjectDesk& desk = ctx.desk;
  if (!desk.open()) {
    ui::TextWrapped("%s %s", tr(desk.messageKey().c_str()), desk.messageDetail().c_str());
    return;
  }
  subjectFinder(ctx);
  ImGui::Separator();
  protocolChoice(ctx);
  ProtocolSpec spec;
  spec.joint = ctx.session.settings().joint;
  spec.side = desk.examSide().value_or(ctx.session.settings().side);
  spec.protocol = desk.protocol;
  missingLine(ctx, spec);
  resultsTable(ctx, spec);
  gradingLine(ctx, spec);
  ImGui::BeginDisabled(!desk.subject() || ctx.session.measurements().empty());
  if (ImGui::Button(desk.examId() ? tr("Save (update the exam)") : tr("Save exam"))) {
    const char* user = std::getenv("USER");
    desk.save(ctx.session, ctx.source.status().identity, user ? user : "");
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(tr("New exam"))) {
    desk.newExam();
    ctx.session.clearMeasurements();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!desk.examId());
  if (ImGui::Button(tr("Report (PDF)"))) desk.writeReport(tr.chinese());
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(tr("History"))) {
    s.show_history = !s.show_history;
    s.layout_dirty = true;
  }
  ui::TextDisabled("%s %s", tr(desk.messageKey().c_str()), desk.messageDetail().c_str());
}

}  // namespace romscope::app
