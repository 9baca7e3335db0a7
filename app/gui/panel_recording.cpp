// Recording: record what the live source sends and stop; replay a recording with a timeline to
// scrub and a speed (slow motion for teaching).
#include <cstdio>
#include <exception>

#include "app/gui/panels.h"

namespace romscope::app {

void drawRecordingPanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "Recording", "###recording", kRecordingPanel, &s.show_recording);
  if (!window) return;
  SourceControl& src = ctx.source;
  if (!src.replaying()) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##record_path", s.recording.record_path.data(),
                     s.recording.record_path.size());
    if (!src.recording()) {
      if (ImGui::Button(tr("Record"))) {
        try {
          src.startRecording(s.recording.record_path.data());
          s.recording.recording_message.clear();
        } catch (const std::exception& e) {
          s.recording.recording_message = e.what();
        }
      }
    } else {
      if (ImGui::Button(tr("Stop recording"))) src.stopRecording();
      ImGui::SameLine();
      ui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "\xE2\x97\x8F REC %llu %s",
                      static_cast<unsigned long long>(src.recordedFrames()), tr("frames"));
      if (src.recordingLost() > 0) {  // frames the writer could not take: shown, never hidden
        ImGui::SameLine();
        ui::TextColored(ImVec4(1, 0.6f, 0, 1), "(%llu %s)",
                        static_cast<unsigned long long>(src.recordingLost()), tr("lost"));
      }
    }
    if (!s.recording.recording_message.empty())
      ui::TextWrapped("%s", s.recording.recording_message.c_str());
  }
  ImGui::Separator();
  if (!src.replaying()) {
    ImGui::SetNextItemWidth(-90);  // room for the button and its (?)
    ImGui::InputText("##replay_path2", s.recording.replay_path.data(),
                     s.recording.replay_path.size());
    ImGui::SameLine();
    if (ImGui::Button(tr("Replay"))) {
      SourceRequest r = src.request();
      r.kind = SourceKind::Recording;
      r.address = s.recording.replay_path.data();
      s.device.source_kind = static_cast<int>(SourceKind::Recording);
      s.device.pending_source = r;
    }
    helpMarker(tr("Replay opens a recording with a timeline"));  // a line less at 1280×720
  } else {
    const double duration = src.replayDuration();
    float pos = static_cast<float>(src.replayPosition());
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%.1f / %.1f s", pos, duration);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderFloat("##timeline", &pos, 0.0f, static_cast<float>(duration), overlay))
      src.seek(pos);
    if (ImGui::Button(src.replayPaused() ? tr("Play") : tr("Pause replay")))
      src.setReplayPaused(!src.replayPaused());
    ImGui::SameLine();
    static const float kSpeeds[] = {0.1f, 0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
    static const char* kSpeedNames[] = {"0.1\xC3\x97", "0.25\xC3\x97", "0.5\xC3\x97",
                                        "1\xC3\x97",   "2\xC3\x97",    "4\xC3\x97"};
    int speed = 3;
    for (int i = 0; i < 6; ++i)
      if (std::abs(kSpeeds[i] - static_cast<float>(src.replaySpeed())) < 1e-3f) speed = i;
    ImGui::SetNextItemWidth(90);
    if (ImGui::Combo(tr("speed"), &speed, kSpeedNames, 6)) src.setReplaySpeed(kSpeeds[speed]);
    if (const Recording* rec = src.replayRecording()) {
      ui::TextDisabled("%zu %s · %s", rec->frames.size(), tr("frames"), rec->header.device.c_str());
      if (rec->truncated)
        ui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "%s", tr("the recording was cut off at the end"));
    }
    if (ImGui::Button(tr("Back to the emulator"))) {
      SourceRequest r = src.request();
      r.kind = SourceKind::Emulator;
      s.device.source_kind = 0;
      s.device.pending_source = r;
    }
  }
}

}  // namespace romscope::app
