# cairo + pango: Debian's libcairo2-dev and libpango1.0-dev, found in third_party/
romscope_library(report
  SOURCES history_plot.cpp exam_report.cpp report_canvas.cpp report_text.cpp report_sections.cpp
          report_tables.cpp report_chart.cpp report_traces.cpp report_method.cpp report_assembly.cpp report_issue.cpp
  DEPS romscope::error romscope::records romscope::sign romscope::joints romscope::grading romscope::exam romscope::io
       nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::CAIRO PkgConfig::PANGOCAIRO)
