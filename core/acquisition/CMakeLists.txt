romscope_library(acquisition
  SOURCES acquisition.cpp session_source.cpp recording_player.cpp recording_source.cpp recording_writer_thread.cpp
  DEPS romscope::ndi romscope::io romscope::tracking readerwriterqueue::readerwriterqueue Threads::Threads)
