# romscope::session — the live session every door drives (measure, record, pivot, the visualiser)
# and the models without a window: no ImGui or GL in here (app/gui draws them).
romscope_library(session SOURCES
  device_source.cpp live_session.cpp signal_guard.cpp
  DEPS romscope::core)
