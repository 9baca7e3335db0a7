romscope_library(io
  SOURCES trc_read.cpp trc_rows.cpp mapped_file.cpp trc_write.cpp c3d_read.cpp c3d_params.cpp c3d_write.cpp marker_file.cpp
          carrier_json.cpp marker_set.cpp json_text.cpp sha256.cpp utc_time.cpp recording.cpp output_file.cpp
          angle_text.cpp
  DEPS romscope::error romscope::tracking romscope::joints nlohmann_json::nlohmann_json)
