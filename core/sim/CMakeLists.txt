romscope_library(sim
  SOURCES exam_model.cpp polaris_emulator.cpp emulator_server.cpp
  DEPS romscope::geometry romscope::tracking romscope::joints romscope::ndi Threads::Threads)
