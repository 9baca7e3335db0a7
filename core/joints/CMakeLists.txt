romscope_library(joints
  SOURCES catalogue.cpp segment.cpp landmark.cpp language.cpp vocabulary.cpp
  DEPS romscope::geometry)
