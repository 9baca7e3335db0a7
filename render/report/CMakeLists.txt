# cairo: Debian's libcairo2-dev, found in third_party/
romscope_library(report
  SOURCES history_plot.cpp
  DEPS romscope::records romscope::joints PkgConfig::CAIRO)
