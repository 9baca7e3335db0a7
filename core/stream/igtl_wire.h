#pragma once
// The OpenIGTLink header as raw bytes (docs/openigtlink.md §1.2): 58 bytes, big-endian, V ·
// TYPE[12] · DEVICE_NAME[20] · TIME_STAMP (32.32 fixed point) · BODY_SIZE · CRC-64 of the body.
// Read by hand because 1.11's MessageHeader::Unpack() refuses V = 2 headers (3D Slicer's first
// message) and then reports a body size of 0, which would put the stream out of step.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace romscope {

inline constexpr std::size_t kIgtlHeaderSize = 58;

struct IgtlHeader {
  std::uint16_t version = 0;
  std::string type;  // trailing NULs removed
  std::string name;
  std::uint64_t timestamp = 0;  // 32.32 fixed point, as on the wire
  std::uint64_t body_size = 0;
  std::uint64_t crc = 0;
};

// Any version: the fields every version shares.
IgtlHeader parseIgtlHeader(std::span<const std::uint8_t, kIgtlHeaderSize> bytes);

// CRC-64 ECMA-182 as OpenIGTLink computes it (libOpenIGTLink's crc64, init 0).
std::uint64_t igtlCrc64(std::span<const std::uint8_t> body);

// Unix nanoseconds ↔ the header's 32.32 fixed-point seconds.
std::uint64_t igtlTimestampFromNs(std::uint64_t unix_ns);
std::uint64_t igtlTimestampToNs(std::uint64_t fixed);

// A V = 1 message of any type: the header (with the body's CRC) and the body. For replies
// 1.11 has no class for (RTS_TRANS, an empty GET_ answer).
std::vector<std::uint8_t> packIgtlMessage(std::string_view type, std::string_view name,
                                          std::uint64_t unix_ns,
                                          std::span<const std::uint8_t> body = {});

}  // namespace romscope
