romscope_library(ndi
  SOURCES crc.cpp codec_command.cpp codec_framer.cpp codec_replies.cpp codec_tracking.cpp codec_bx.cpp
          transport_serial.cpp transport_serial_termios2.cpp transport_tcp.cpp transport_fd.cpp rom_file.cpp session.cpp
  DEPS romscope::error romscope::tracking romscope::io)
