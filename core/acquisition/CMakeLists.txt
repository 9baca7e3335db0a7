romscope_core_library(acquisition SOURCES acquisition.cpp session_source.cpp DEPS
                          romscope::ndi readerwriterqueue::readerwriterqueue Threads::Threads)
