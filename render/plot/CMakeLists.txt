# romscope::plot — ImGui draw-list widgets (strip charts, the 3D marker view) and their ring
# buffers; knows nothing of GL or the app.
romscope_library(plot
  SOURCES strip_chart.cpp marker_view.cpp
  DEPS PkgConfig::IMGUI glm::glm)
