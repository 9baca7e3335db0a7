#pragma once
// romscope sim: the built-in Polaris emulator on a pseudo-terminal or TCP (core/sim).
#include <string>

namespace romscope::app {

struct SimOptions {
  bool pty = false;
  std::string tcp;  // "HOST:PORT"; default 127.0.0.1:8765 when --tcp is given empty
  std::string joint = "elbow";
  std::string side = "right";
  std::string carriers_path;  // optional carrier JSON (default: assets' default carriers)
  unsigned seed = 1;
  double seconds = 0;  // 0: run until Ctrl-C
  std::string truth_csv;
  double noise_mm = 0.25;
  double distortion_mm = 0;
  double corrupt = 0, line_noise = 0, stall = 0;
  int stall_ms = 200;
  double disconnect_after = 0;
};
int runSim(const SimOptions& options);

}  // namespace romscope::app
