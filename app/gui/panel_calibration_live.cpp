// Calibration panel, live part: pivot the pointer, digitise the joint's landmarks (guided), record
// the functional movement, compute and save CAL.json (app/session/calibration_workflow.h).
#include <cstdio>
#include <memory>

#include "app/gui/app.h"
#include "app/gui/panels.h"
#include "core/calibration/calibration_file.h"
#include "core/joints/landmark.h"

namespace romscope::app {
namespace {

void pointerRow(PanelContext& ctx, ExamSettings* e, bool* changed) {
  PanelState& s = ctx.state;
  ImGui::SetNextItemWidth(-110);
  ImGui::InputTextWithHint("##pointer", ctx.tr("pointer file (JSON)"),
                           s.calibration.pointer_path.data(), s.calibration.pointer_path.size());
  ImGui::SameLine();
  if (ImGui::Button(ctx.tr("Use"))) {
    try {
      e->pointer = loadPointer(s.calibration.pointer_path.data());
      s.calibration.live_message.clear();
      *changed = true;
    } catch (const std::exception& ex) {
      s.calibration.live_message = ex.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button(ctx.tr("Stop")) && e->pointer) {
    e->pointer.reset();
    *changed = true;
  }
}

// The pivot's result in the panel's language (the workflow words it in English, for the log).
std::string pivotSummary(const PivotResult& p, const Translator& tr) {
  char line[192];
  std::snprintf(line, sizeof line,
                tr("pivot RMS %.2f mm (max %.2f), %d frames, %.0f° of rotation"), p.rms_mm,
                p.max_mm, p.frames, p.rotation_deg);
  return line;
}

// What the workflow said, in the panel's language: the pivot's result where it is that (the
// same words in English), else the workflow's own text looked up.
std::string workflowMessage(const CalibrationWorkflow& w, const std::string& said,
                            const Translator& tr) {
  if (w.pivot() && said == pivotSummary(*w.pivot(), Translator{}))
    return pivotSummary(*w.pivot(), tr);
  return tr(said.c_str());
}

void pivotRow(PanelContext& ctx, CalibrationWorkflow& w) {
  PanelState& s = ctx.state;
  if (!w.pivoting()) {
    if (ImGui::Button(ctx.tr(w.live() ? "Pivot again" : "Pivot the pointer"))) w.startPivot();
  } else {
    if (ImGui::Button(ctx.tr("Finish pivot")))
      s.calibration.live_message = workflowMessage(w, w.finishPivot(), ctx.tr);
    ImGui::SameLine();
    ui::Text("%d %s", w.pivotFrames(), ctx.tr("frames"));
  }
  helpMarker(ctx.tr("Rest the tip in a divot and turn the pointer about two axes for 15 s."));
}

void landmarkTable(PanelContext& ctx, CalibrationWorkflow& w) {
  LiveCalibration& live = *w.live();
  if (!ImGui::BeginTable("##landmarks", 3,
                         ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
    return;
  for (const auto& key : w.landmarks()) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const bool armed = live.armed() && *live.armed() == key;
    if (ImGui::Selectable(key.c_str(), armed)) w.arm(key);
    if (const auto k = parseLandmarkKey(key); k && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", std::string(k->info->description).c_str());
    ImGui::TableNextColumn();
    if (const auto it = live.landmarks().find(key); it != live.landmarks().end()) {
      ui::Text("\xE2\x9C\x93 %.1f mm", it->second.spread_mm);  // ✓ and the spread
    } else if (armed) {
      ImGui::ProgressBar(static_cast<float>(live.holdProgress()), ImVec2(-1, 0),
                         ctx.tr("hold still"));
    } else {
      ui::TextDisabled("\xE2\x80\x94");
    }
    ImGui::TableNextColumn();
    if (armed) {  // the live tip in the frame of the bone being touched (its carrier)
      const MarkerSet& set = w.live()->markerSet();
      const auto k = parseLandmarkKey(key);
      const MarkerSetCarrier* own = k ? set.forSegment(k->info->segment, k->side) : nullptr;
      if (const auto tip = live.tipIn(own ? own->def.name : set.carriers[1].def.name))
        ui::TextDisabled("%.0f %.0f %.0f", tip->x(), tip->y(), tip->z());
    }
  }
  ImGui::EndTable();
  // 'D' on the keyboard: ImGui 1.86 indexes keys by the GLFW backend's codes (ASCII for letters)
  const bool key = !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('D', false);
  if (ImGui::Button(ctx.tr("Digitise now")) || key) live.digitiseNow();
  ImGui::SameLine();
  ImGui::Checkbox(ctx.tr("guided"), &w.guided);
}

void functionalRow(PanelContext& ctx, CalibrationWorkflow& w) {
  if (!w.hasFunctional()) return;
  LiveCalibration& live = *w.live();
  if (!live.recordingFunctional()) {
    if (ImGui::Button(ctx.tr("Record functional movement")))
      live.startFunctional(w.joint(), w.side());
    helpMarker(
        ctx.tr("Hip, shoulder: circles of the limb (hip centre by SCoRE). Knee, elbow: "
               "flexion and extension (axis by SARA). At least 20° of motion, 45° is better."));
  } else {
    if (ImGui::Button(ctx.tr("Stop recording##functional"))) live.stopFunctional();
    ImGui::SameLine();
    const double span = live.functionalSpanDeg();
    char text[48];
    std::snprintf(text, sizeof text, "%.0f\xC2\xB0 / 45\xC2\xB0", span);
    ImGui::ProgressBar(static_cast<float>(std::min(1.0, span / 45.0)), ImVec2(-1, 0), text);
  }
}

// The built-in emulator's examiner calibrates (pivot, landmarks in calibrationLandmarks order,
// the functional movement, then the exam); the workflow follows its timetable.
void followExaminerButton(PanelContext& ctx, ExamSettings* e, bool* changed) {
  PanelState& s = ctx.state;
  if (ctx.source.request().kind != SourceKind::Emulator) return;
  if (!ImGui::Button(ctx.tr("Emulator: the examiner calibrates"))) return;
  ExamConfig exam;
  exam.joint = e->joint;
  exam.side = e->side;
  exam.calibration_session = true;
  s.calibration.follow_schedule = ExamSimulator(exam).schedule();
  e->pointer = PointerDefinition{ExamConfig::defaultPointer(), std::nullopt, std::nullopt};
  e->calibration.reset();
  *changed = true;
  SourceRequest r = ctx.source.request();
  r.calibration_session = true;
  r.misalign_deg = kExaminerMisalignDeg;  // the carriers are strapped on off the anatomy
  s.device.pending_source = r;
  s.calibration.follow_examiner = true;
  s.calibration.follow_from_frame = ctx.session.frames() + 2;  // after the emulator restarts
  s.calibration.live_message =
      ctx.tr("following the examiner: pivot, landmarks, functional movement");
}

}  // namespace

bool drawLiveCalibration(PanelContext& ctx, ExamSettings* e) {
  PanelState& s = ctx.state;
  bool changed = false;
  // open while a calibration session runs: the armed landmark and the pivot's progress show
  if (ctx.session.workflow().active() && !s.calibration.pointer_section_opened) {
    ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    s.calibration.pointer_section_opened = true;
  }
  if (!ImGui::CollapsingHeader(ctx.tr("Calibrate with a pointer"))) return changed;
  pointerRow(ctx, e, &changed);
  followExaminerButton(ctx, e, &changed);
  CalibrationWorkflow& w = ctx.session.workflow();
  if (w.active()) {
    ui::TextColored(
        ctx.session.pointerPose() ? ImVec4(0.4f, 0.85f, 0.4f, 1) : ImVec4(1, 0.6f, 0.2f, 1), "%s",
        ctx.tr(ctx.session.pointerPose() ? "pointer seen" : "pointer not seen"));
    pivotRow(ctx, w);
    if (w.live()) {
      landmarkTable(ctx, w);
      functionalRow(ctx, w);
      if (ImGui::Button(ctx.tr("Compute calibration"))) {
        std::string error;
        if (auto cal = w.compute(&error)) {
          e->calibration = std::make_shared<const Calibration>(std::move(*cal));
          e->calibration_path = "(live)";
          changed = true;
          s.calibration.live_message = ctx.tr("calibration computed and applied");
        } else {
          s.calibration.live_message = error;
        }
      }
    }
  }
  if (!s.calibration.live_message.empty())
    ui::TextWrapped("%s", s.calibration.live_message.c_str());
  if (e->calibration) {
    ImGui::SetNextItemWidth(-110);
    ImGui::InputTextWithHint("##save_cal", ctx.tr("save as (CAL.json)"),
                             s.calibration.save_calibration_path.data(),
                             s.calibration.save_calibration_path.size());
    ImGui::SameLine();
    if (ImGui::Button(ctx.tr("Save"))) {
      try {
        writeCalibration(s.calibration.save_calibration_path.data(), *e->calibration);
        s.calibration.live_message =
            std::string(ctx.tr("saved")) + " " + s.calibration.save_calibration_path.data();
      } catch (const std::exception& ex) {
        s.calibration.live_message = ex.what();
      }
    }
  }
  return changed;
}

void followExaminer(PanelContext& ctx) {
  PanelState& s = ctx.state;
  ExamSession& session = ctx.session;
  CalibrationWorkflow& w = session.workflow();
  if (!s.calibration.follow_examiner || !w.active() ||
      session.frames() < s.calibration.follow_from_frame)
    return;
  std::string message;
  const bool exam_begun = session.timeS() > s.calibration.follow_schedule.exam.start_s + 0.5;
  if (auto cal = w.follow(s.calibration.follow_schedule, session.timeS(), &message)) {
    ExamSettings e = session.settings();
    e.calibration = std::make_shared<const Calibration>(std::move(*cal));
    e.calibration_path = "(live)";
    session.apply(e);  // the same carriers: the source goes on
    s.exam.auto_exam_started = false;
  }
  if (!message.empty()) s.calibration.live_message = workflowMessage(w, message, ctx.tr);
  if (exam_begun) s.calibration.follow_examiner = false;
}

}  // namespace romscope::app
