# CN-2016 C.7 joint-function loss and % of normal; no window, GL or ImGui.
romscope_library(grading
  SOURCES cn2016_tables.cpp table_rom.cpp grade.cpp aaos.cpp exam_grading.cpp grade_json.cpp
  DEPS romscope::error romscope::joints romscope::exam)
