# romscope::plot — ImGui draw-list widgets (strip charts, the 3D marker view) over the ring
# buffers of core/acquisition; knows nothing of GL or the app.
romscope_library(plot
  SOURCES strip_chart.cpp marker_view.cpp
  # acquisition: the ring buffers the charts read (core/acquisition/ring_buffer.h, header only)
  DEPS romscope::acquisition PkgConfig::IMGUI glm::glm
  # io: how a value is written for a person (core/io/angle_text.h), in the .cpp only
  PRIVATE_DEPS romscope::io)
