romscope_library(joints
  SOURCES catalogue.cpp segment.cpp landmark.cpp
  DEPS romscope::geometry)
