romscope_library(joints
  SOURCES catalogue.cpp
  DEPS romscope::geometry)
