// CRC-16/ARC (docs/combined-api.md §2.3): reflected polynomial 0xA001, init 0, no final XOR.
#include "core/ndi/crc.h"

#include <array>

namespace romscope::ndi {
namespace {

// kTables[0] is the classic byte table; kTables[k] advances a byte k positions further, so the
// span overload can fold 8 bytes per step ("slicing by 8"), which halves a BX body's CRC time.
using Tables = std::array<std::array<std::uint16_t, 256>, 8>;

constexpr Tables makeTables() {
  Tables t{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (crc >> 1) ^ 0xA001u : crc >> 1;
    t[0][i] = static_cast<std::uint16_t>(crc);
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (unsigned i = 0; i < 256; ++i) {
      const std::uint16_t prev = t[k - 1][i];
      t[k][i] = static_cast<std::uint16_t>((prev >> 8) ^ t[0][prev & 0xFFu]);
    }
  }
  return t;
}

constexpr Tables kTables = makeTables();
static_assert(kTables[0][1] == 0xC0C1 && kTables[0][255] == 0x4040, "CRC-16/ARC table");

inline std::uint16_t update(std::uint16_t crc, std::uint8_t byte) {
  return static_cast<std::uint16_t>((crc >> 8) ^ kTables[0][(crc ^ byte) & 0xFFu]);
}

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    const unsigned lo = (p[0] | (p[1] << 8)) ^ crc;
    crc = static_cast<std::uint16_t>(kTables[7][lo & 0xFFu] ^ kTables[6][lo >> 8] ^
                                     kTables[5][p[2]] ^ kTables[4][p[3]] ^ kTables[3][p[4]] ^
                                     kTables[2][p[5]] ^ kTables[1][p[6]] ^ kTables[0][p[7]]);
  }
  for (; n > 0; --n) crc = update(crc, *p++);
  return crc;
}

std::uint16_t crc16(std::string_view text, std::uint16_t crc) {
  return crc16(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                             text.size()),
               crc);
}

std::string crcHex(std::uint16_t crc) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string out(4, '0');
  for (int i = 3; i >= 0; --i) {
    out[static_cast<std::size_t>(i)] = kDigits[crc & 0xFu];
    crc = static_cast<std::uint16_t>(crc >> 4);
  }
  return out;
}

}  // namespace romscope::ndi
