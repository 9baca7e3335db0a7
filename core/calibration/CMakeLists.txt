romscope_library(calibration
  SOURCES anatomical_frame.cpp calibration.cpp calibration_file.cpp trial_poses.cpp functional.cpp pivot.cpp
  DEPS romscope::geometry romscope::tracking romscope::joints romscope::io)
