romscope_core_library(
    sim SOURCES exam_model.cpp DEPS romscope::geometry romscope::tracking romscope::joints)
