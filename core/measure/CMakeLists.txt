romscope_library(measure
  SOURCES pipeline.cpp neutral.cpp rom.cpp accuracy_study.cpp angle_csv.cpp frame_observer.cpp
  DEPS romscope::geometry romscope::tracking romscope::joints)
