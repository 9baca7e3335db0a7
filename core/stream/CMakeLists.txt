# romscope::stream: live streaming over OpenIGTLink. Our own POSIX listening socket and I/O
# thread; libOpenIGTLink (third_party glue) only packs the messages, so it stays PRIVATE.
romscope_library(stream
  SOURCES igtl_names.cpp igtl_frame.cpp igtl_messages.cpp igtl_wire.cpp igtl_server.cpp
          igtl_client.cpp
  DEPS romscope::error romscope::measure romscope::joints romscope::tracking Threads::Threads)
target_link_libraries(romscope_stream PRIVATE OpenIGTLink::OpenIGTLink)
