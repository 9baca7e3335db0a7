romscope_library(exam
  SOURCES exam_record.cpp direction.cpp stillness.cpp exam_run.cpp trial_trace.cpp protocol.cpp exam_json.cpp
          plausibility.cpp
  DEPS romscope::joints romscope::measure romscope::geometry romscope::io)
