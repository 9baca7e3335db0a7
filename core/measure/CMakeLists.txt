romscope_library(measure
  SOURCES pipeline.cpp neutral.cpp rom.cpp accuracy_study.cpp accuracy_trial.cpp
          accuracy_noise.cpp angle_csv.cpp angle_batch.cpp frame_observer.cpp calibrated.cpp trial_setup.cpp
          recorded_markers.cpp
  DEPS romscope::error romscope::geometry romscope::tracking romscope::joints romscope::io romscope::calibration)
