romscope_library(sim
  SOURCES exam_model.cpp polaris_emulator.cpp polaris_emulator_commands.cpp polaris_emulator_ports.cpp
          polaris_emulator_frames.cpp polaris_emulator_faults.cpp polaris_emulator_legacy.cpp emulator_server.cpp anatomical_subject.cpp
  DEPS romscope::error romscope::geometry romscope::tracking romscope::joints romscope::ndi romscope::io romscope::calibration Threads::Threads)
