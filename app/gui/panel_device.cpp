// Device: what the frames come from, its state, rate, frame counter and fault counters; switching
// to a serial port, a TCP address or a recording; Streaming: the OpenIGTLink server for 3D Slicer.
#include <algorithm>
#include <cstdio>

#include "app/gui/panels.h"

namespace romscope::app {
namespace {

ImVec4 stateColour(AcquisitionState s) {
  switch (s) {
    case AcquisitionState::Tracking:
      return ImVec4(0.35f, 0.85f, 0.4f, 1);
    case AcquisitionState::Connecting:
    case AcquisitionState::Reconnecting:
      return ImVec4(0.95f, 0.8f, 0.3f, 1);
    case AcquisitionState::Lost:
      return ImVec4(1.0f, 0.35f, 0.25f, 1);
    default:
      return ImVec4(0.7f, 0.7f, 0.7f, 1);
  }
}

// Streaming: start/stop on [HOST:]PORT, then the clients, what was sent and what each dropped.
void drawStreaming(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  StreamControl& stream = ctx.stream;
  // folded until wanted, so the panel's device part fits a 1366×768 screen; open while serving
  if (stream.running()) ImGui::SetNextItemOpen(true, ImGuiCond_Always);
  const bool open = ImGui::CollapsingHeader(tr("Streaming (OpenIGTLink)"));
  ImGui::SameLine();
  helpMarker(tr("Loopback unless a host is given (0.0.0.0:PORT: every interface)"));
  if (!open) return;
  if (!stream.running()) {
    ImGui::SetNextItemWidth(-80);
    ImGui::InputTextWithHint("##igtl_address", "[HOST:]PORT", s.device.stream_address.data(),
                             s.device.stream_address.size());
    ImGui::SameLine();
    if (ImGui::Button(tr("Start")))
      stream.start(s.device.stream_address.data(), static_cast<double>(s.device.stream_rate_hz));
    ImGui::SetNextItemWidth(80);
    ImGui::InputFloat(tr("max rate, Hz (0: every frame)"), &s.device.stream_rate_hz, 0, 0, "%.0f");
    if (!stream.message().empty())
      ui::TextColored(ImVec4(1.0f, 0.35f, 0.25f, 1), "%s", stream.message().c_str());
    return;
  }
  const IgtlServerStats st = stream.stats();
  ui::Text("%s %s", tr("serving on"), stream.address().c_str());
  ImGui::SameLine();
  if (ImGui::Button(tr("Stop"))) stream.stop();
  ui::Text("%s %zu   %s %llu   %s %llu", tr("clients"), st.clients.size(), tr("messages sent"),
           static_cast<unsigned long long>(st.messages_sent), tr("dropped"),
           static_cast<unsigned long long>(st.dropped));
  if (st.clients.empty() ||
      !ImGui::BeginTable("igtl_clients", 4, ImGuiTableFlags_SizingStretchProp))
    return;
  ImGui::TableSetupColumn(tr("client"));
  ImGui::TableSetupColumn(tr("frames"));
  ImGui::TableSetupColumn(tr("dropped"));
  ImGui::TableSetupColumn(tr("queued"));
  ui::TableHeadersRow();
  for (const auto& c : st.clients) {
    ImGui::TableNextColumn();
    ui::TextUnformatted(c.peer.c_str());
    ImGui::TableNextColumn();
    ui::Text("%llu", static_cast<unsigned long long>(c.frames_sent));
    ImGui::TableNextColumn();
    ui::Text("%llu", static_cast<unsigned long long>(c.dropped));
    ImGui::TableNextColumn();
    ui::Text("%zu", c.queued);
  }
  ImGui::EndTable();
}

}  // namespace

const char* stateText(const Translator& tr, AcquisitionState s) {
  switch (s) {
    case AcquisitionState::Stopped:
      return tr("stopped");
    case AcquisitionState::Connecting:
      return tr("connecting");
    case AcquisitionState::Tracking:
      return tr("tracking");
    case AcquisitionState::Lost:
      return tr("link lost");
    case AcquisitionState::Reconnecting:
      return tr("reconnecting");
    case AcquisitionState::Finished:
      return tr("finished");
  }
  return "";
}

// How many counters fit a row without breaking a label inside a word: up to five (two rows fit
// a 720-line screen), fewer where the panel is narrow or the language's labels are long.
static int counterColumns(const Translator& tr) {
  static constexpr const char* kLabels[] = {"rate",       "frame",     "dropped", "reconnects",
                                            "CRC errors", "timeouts",  "resyncs", "frames",
                                            "missed",     "TX polling"};
  float widest = 0;
  for (const char* label : kLabels) widest = std::max(widest, ImGui::CalcTextSize(tr(label)).x);
  const float cell = widest + 2 * ImGui::GetStyle().CellPadding.x + 2;
  const int fit = static_cast<int>(ImGui::GetContentRegionAvail().x / cell);
  return std::clamp(fit, 2, 5);
}

// The acquisition's counters, as many to a row as fit whole
static void deviceCounters(PanelContext& ctx, const SourceStatus& st) {
  const Translator& tr = ctx.tr;
  if (!ImGui::BeginTable("device_counters", counterColumns(tr), ImGuiTableFlags_SizingStretchSame))
    return;
  const AcquisitionCounters& c = st.counters;
  ImGui::TableNextColumn();
  ui::Text("%s\n%.1f Hz", tr("rate"), st.rate_hz);
  ImGui::TableNextColumn();
  ui::Text("%s\n%u", tr("frame"), ctx.session.deviceFrame());
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("dropped"), static_cast<unsigned long long>(c.dropped));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("reconnects"), static_cast<unsigned long long>(c.reconnects));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("CRC errors"), static_cast<unsigned long long>(c.crc_errors));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("timeouts"), static_cast<unsigned long long>(c.timeouts));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("resyncs"), static_cast<unsigned long long>(c.resyncs));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("frames"), static_cast<unsigned long long>(c.frames));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("missed"), static_cast<unsigned long long>(c.missed_frames));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("Tracker frames never delivered: skipped by the device, or "
                               "missed while the link was down"));
  ImGui::TableNextColumn();
  ui::Text("%s\n%llu", tr("TX polling"), static_cast<unsigned long long>(c.tx_fallbacks));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", tr("Links that fell back from binary (BX) to text (TX) replies "
                               "after repeated BX failures"));
  ImGui::EndTable();
}

void drawDevicePanel(PanelContext& ctx) {
  PanelState& s = ctx.state;
  const Translator& tr = ctx.tr;
  const PanelWindow window(ctx, "Device", "###device", kDevicePanel, &s.show_device);
  if (!window) return;
  const SourceStatus& st = ctx.source.status();
  ui::TextColored(stateColour(st.state), "\xE2\x97\x8F %s", stateText(tr, st.state));
  ImGui::SameLine();
  ui::TextWrapped("%s", tr(st.description.c_str()));  // a path stays as it is
  deviceCounters(ctx, st);
  if (!st.last_message.empty()) ui::TextDisabled("%s", st.last_message.c_str());

  ImGui::Separator();
  const char* kinds[] = {tr("Built-in emulator"), tr("Serial port"), tr("TCP"), tr("Recording")};
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##source_kind", &s.device.source_kind, kinds, 4) &&
      s.device.source_kind == static_cast<int>(SourceKind::Serial))
    s.device.ports = listSerialPorts();  // offer what is plugged in now
  SourceRequest request = ctx.source.request();
  request.kind = static_cast<SourceKind>(s.device.source_kind);
  bool connect = false;
  switch (request.kind) {
    case SourceKind::Emulator:
      connect = ImGui::Button(tr("Restart emulator"));
      break;
    case SourceKind::Serial: {
      if (ImGui::Button(tr("Scan ports"))) s.device.ports = listSerialPorts();
      ImGui::SameLine();
      if (s.device.ports.empty()) {
        ui::TextDisabled("%s", tr("no /dev/serial/by-id, ttyUSB or ttyACM"));
      } else {
        s.device.port_choice =
            std::clamp(s.device.port_choice, 0, static_cast<int>(s.device.ports.size()) - 1);
        ImGui::SetNextItemWidth(-1);
        if (ImGui::BeginCombo(
                "##port", s.device.ports[static_cast<std::size_t>(s.device.port_choice)].c_str())) {
          for (int i = 0; i < static_cast<int>(s.device.ports.size()); ++i)
            if (ImGui::Selectable(s.device.ports[static_cast<std::size_t>(i)].c_str(),
                                  i == s.device.port_choice)) {
              s.device.port_choice = i;
              std::snprintf(s.device.serial_path.data(), s.device.serial_path.size(), "%s",
                            s.device.ports[static_cast<std::size_t>(i)].c_str());
            }
          ImGui::EndCombo();
        }
      }
      ImGui::SetNextItemWidth(-80);
      ImGui::InputTextWithHint("##serial", "/dev/ttyUSB0", s.device.serial_path.data(),
                               s.device.serial_path.size());
      ImGui::SameLine();
      connect = ImGui::Button(tr("Connect"));
      request.address = s.device.serial_path.data();
      break;
    }
    case SourceKind::Tcp:
      ImGui::SetNextItemWidth(-80);
      ImGui::InputTextWithHint("##tcp", "HOST:PORT", s.device.tcp_address.data(),
                               s.device.tcp_address.size());
      ImGui::SameLine();
      connect = ImGui::Button(tr("Connect"));
      request.address = s.device.tcp_address.data();
      break;
    case SourceKind::Recording:
      ImGui::SetNextItemWidth(-80);
      ImGui::InputTextWithHint("##replay", "FILE.rsrec", s.recording.replay_path.data(),
                               s.recording.replay_path.size());
      ImGui::SameLine();
      connect = ImGui::Button(tr("Open"));
      request.address = s.recording.replay_path.data();
      break;
  }
  if (connect) s.device.pending_source = request;
  drawStreaming(ctx);
}

}  // namespace romscope::app
