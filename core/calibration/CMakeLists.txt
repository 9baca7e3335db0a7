romscope_library(calibration
  SOURCES anatomical_frame.cpp calibration.cpp calibration_file.cpp live_calibration.cpp pointer_session.cpp trial_poses.cpp functional.cpp pivot.cpp pointer_file.cpp
  DEPS romscope::error romscope::geometry romscope::tracking romscope::joints romscope::io)
