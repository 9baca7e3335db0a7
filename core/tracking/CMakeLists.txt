romscope_library(tracking
  SOURCES carrier.cpp labeling.cpp carrier_check.cpp
  DEPS romscope::error romscope::geometry)
