#pragma once
// Private to the TX/BX codec (codec_tracking.cpp, codec_bx.cpp): what the two share.
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/tracking/tracker_frame.h"

namespace romscope::ndi::detail {

inline constexpr std::uint16_t kReplySingleStray = 0x0004;
// BX marker information: 10 bytes, marker i in byte 9 − i / 2, low nibble for even i
inline constexpr std::size_t kBxMarkerInfoBytes = 10;
inline std::size_t bxMarkerByte(int i) {
  return kBxMarkerInfoBytes - 1 - static_cast<std::size_t>(i / 2);
}
inline constexpr std::uint8_t kHandleValid = 0x01;
inline constexpr std::uint8_t kHandleMissing = 0x02;
inline constexpr std::uint8_t kHandleDisabled = 0x04;

// Only called on failure, so the formatting cost stays off the hot path.
[[gnu::format(printf, 2, 3)]] inline bool fail(std::string* error, const char* fmt, ...) {
  if (error) {
    char buf[256];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    *error = buf;
  }
  return false;
}

inline void resetFrame(TrackerFrame* frame) {
  frame->tool_count = 0;
  frame->stray_count = 0;
  frame->strays_dropped = 0;
  frame->system_status = 0;
}

}  // namespace romscope::ndi::detail
