#pragma once
// CRC-16/ARC as the NDI Combined API uses it: polynomial 0x8005 reflected (0xA001), init 0, no
// final XOR. ASCII replies carry it as 4 upper-case hex digits, binary replies as 2 bytes LE.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace romscope::ndi {

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);
std::uint16_t crc16(std::string_view text, std::uint16_t crc = 0);
std::string crcHex(std::uint16_t crc);  // "A896"

}  // namespace romscope::ndi
