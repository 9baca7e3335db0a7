#include "app/session/device_source.h"

#include <filesystem>
#include <fstream>

#include "core/acquisition/recording_source.h"
#include "core/acquisition/session_source.h"

namespace romscope::app {
namespace {

bool isRecording(const std::string& path) {
  // only regular files: opening a serial device (or a pty) to peek would disturb it
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  return in.read(magic, 8) && std::string(magic, 8) == "RSREC001";
}

}  // namespace

std::vector<std::string> splitList(const std::string& csv) {
  std::vector<std::string> out;
  std::string item;
  for (char c : csv + ",") {
    if (c == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

sim::EmulatorConfig emulatorConfigFor(const DeviceSpec& spec) {
  sim::EmulatorConfig emu;
  emu.exam = emulatedExam({spec.joint, spec.side, spec.seed, spec.misalign_deg, spec.reach_fraction,
                           spec.noise_mm, spec.sim_proximal, spec.sim_distal});
  emu.exam.pointer = spec.sim_pointer;
  emu.exam.pointer_tip_mm = spec.sim_pointer_tip_mm;
  emu.exam.calibration_session = spec.sim_calibration_session;
  emu.seed = spec.seed;
  return emu;
}

DeviceSource openDevice(const DeviceSpec& spec) {
  DeviceSource out;
  if (spec.device != "sim" && isRecording(spec.device)) {
    const std::string path = spec.device;
    const double speed = spec.replay_speed;
    out.factory = [path, speed] { return std::make_unique<RecordingSource>(path, speed); };
    out.description = "recording " + path;
    out.replay = true;
    return out;
  }
  ndi::SessionConfig session;
  session.device = spec.device;
  for (const auto& t : spec.tool_roms) session.tool_roms.emplace_back(t);
  if (spec.device == "sim") {
    out.emulator = sim::EmulatorServer::startPty(emulatorConfigFor(spec));
    session.device = out.emulator->address();
    out.description = "built-in emulator on " + session.device;
  } else {
    out.description = spec.device;
  }
  out.factory = [session] { return std::make_unique<SessionSource>(session); };
  return out;
}

}  // namespace romscope::app
