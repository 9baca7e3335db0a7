#pragma once
// Shared by the codec tests: reply bytes written as hex in the test, and a BX reply's body.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/ndi/codec.h"

namespace romscope::ndi::test {

// "c4 a5 2d 00 …" → bytes; spaces and separators are skipped.
inline std::vector<std::uint8_t> hexBytes(std::string_view hex) {
  std::vector<std::uint8_t> out;
  std::uint32_t v = 0;
  int nibbles = 0;
  for (const char c : hex) {
    std::uint32_t d;
    if (!parseHex(std::string_view(&c, 1), &d)) continue;  // spaces and separators
    v = (v << 4) | d;
    if (++nibbles == 2) {
      out.push_back(static_cast<std::uint8_t>(v));
      v = 0;
      nibbles = 0;
    }
  }
  return out;
}

// The body of a BX reply: the bytes between the 6-byte header and the 2-byte body CRC.
inline std::vector<std::uint8_t> bodyOf(const std::vector<std::uint8_t>& frame) {
  return std::vector<std::uint8_t>(frame.begin() + 6, frame.end() - 2);
}

}  // namespace romscope::ndi::test
