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
  bool broken_bx = false;     // every BX reply with a wrong CRC (a firmware that mishandles BX)
  double misalign_deg = 25;   // carriers strapped on 0.5–1.5× this off the anatomy (seeded)
  double reach_percent = 90;  // the subject's reach in each direction, % of the normal range
  std::string write_static;   // DIR: write the subject's static trial and marker set there
  std::string pointer_path;   // pointer JSON: the examiner pivots this pointer in a divot
  // the examiner calibrates first (ExamConfig::calibration_session): pivot, landmarks touched
  // with the pointer, the functional movement, then the exam
  bool calibration_session = false;
};
int runSim(const SimOptions& options);

}  // namespace romscope::app
