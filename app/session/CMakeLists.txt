# romscope::session — the live session every door drives (measure, record, pivot, the visualiser)
# and the models without a window: no ImGui or GL in here (app/gui draws them).
romscope_library(session SOURCES
  device_source.cpp live_session.cpp signal_guard.cpp
  calibration_workflow.cpp exam_session.cpp live_grading.cpp scripted_exam.cpp source_control.cpp
  stream_control.cpp subject_desk.cpp
  # report: the subject desk's PDF reports (cairo); no ImGui (the ring buffers are core's)
  DEPS romscope::core romscope::report)
target_compile_definitions(romscope_session PRIVATE ROMSCOPE_VERSION_STRING="${PROJECT_VERSION}")
