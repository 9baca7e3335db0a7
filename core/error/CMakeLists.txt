# romscope::error: the one error vocabulary (romscope::Error, its kinds and exit codes).
romscope_library(error SOURCES error.cpp)
