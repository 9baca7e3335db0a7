romscope_library(io
  SOURCES trc_read.cpp trc_write.cpp carrier_json.cpp recording.cpp
  DEPS romscope::tracking nlohmann_json::nlohmann_json)
