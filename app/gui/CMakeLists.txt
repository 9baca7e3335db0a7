# romscope::gui — the visualiser: window, frame loop, panels, drawing only; the models it draws
# are in romscope::session (app/session).
romscope_library(gui SOURCES
  app.cpp fonts.cpp humanoid_view.cpp i18n.cpp panel_angles.cpp
  panel_device.cpp panel_exam.cpp panel_layout.cpp panel_markers.cpp panel_plots.cpp
  panel_recording.cpp panel_teaching.cpp panel_calibration.cpp panel_calibration_live.cpp window.cpp
  panel_subject.cpp panel_history.cpp gimbal.cpp presentation.cpp
  DEPS romscope::session romscope::core romscope::render romscope::report romscope::plot romscope::humanoid PkgConfig::IMGUI PkgConfig::FONTCONFIG glfw
       OpenGL::GL)
target_compile_definitions(romscope_gui PRIVATE
  ROMSCOPE_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  ROMSCOPE_VERSION_STRING="${PROJECT_VERSION}")
