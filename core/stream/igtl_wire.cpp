#include "core/stream/igtl_wire.h"

#include <algorithm>
#include <cstring>
#include <igtl_header.h>
#include <igtl_util.h>

namespace romscope {
namespace {

std::uint64_t bigEndian(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

std::string field(const std::uint8_t* p, std::size_t size) {
  std::size_t n = 0;
  while (n < size && p[n] != 0) ++n;
  return std::string(reinterpret_cast<const char*>(p), n);
}

}  // namespace

IgtlHeader parseIgtlHeader(std::span<const std::uint8_t, kIgtlHeaderSize> b) {
  IgtlHeader h;
  h.version = static_cast<std::uint16_t>(bigEndian(&b[0], 2));
  h.type = field(&b[2], IGTL_HEADER_TYPE_SIZE);
  h.name = field(&b[14], IGTL_HEADER_NAME_SIZE);
  h.timestamp = bigEndian(&b[34], 8);
  h.body_size = bigEndian(&b[42], 8);
  h.crc = bigEndian(&b[50], 8);
  return h;
}

std::uint64_t igtlCrc64(std::span<const std::uint8_t> body) {
  // crc64 takes a non-const pointer but only reads
  return crc64(const_cast<unsigned char*>(body.data()), body.size(), 0);
}

std::uint64_t igtlTimestampFromNs(std::uint64_t unix_ns) {
  const std::uint64_t sec = unix_ns / 1000000000ull;
  const std::uint64_t ns = unix_ns % 1000000000ull;
  return (sec << 32) | ((ns << 32) / 1000000000ull);
}

std::uint64_t igtlTimestampToNs(std::uint64_t fixed) {
  const std::uint64_t sec = fixed >> 32;
  const std::uint64_t frac = fixed & 0xffffffffull;
  return sec * 1000000000ull + ((frac * 1000000000ull + (1ull << 31)) >> 32);
}

std::vector<std::uint8_t> packIgtlMessage(std::string_view type, std::string_view name,
                                          std::uint64_t unix_ns,
                                          std::span<const std::uint8_t> body) {
  igtl_header h{};
  h.version = 1;  // IGTL_HEADER_VERSION of 1.11
  std::memcpy(h.name, type.data(), std::min<std::size_t>(type.size(), IGTL_HEADER_TYPE_SIZE));
  std::memcpy(h.device_name, name.data(),
              std::min<std::size_t>(name.size(), IGTL_HEADER_NAME_SIZE));
  h.timestamp = igtlTimestampFromNs(unix_ns);
  h.body_size = body.size();
  h.crc = igtlCrc64(body);
  igtl_header_convert_byte_order(&h);
  std::vector<std::uint8_t> out(kIgtlHeaderSize + body.size());
  std::memcpy(out.data(), &h, kIgtlHeaderSize);
  if (!body.empty()) std::memcpy(out.data() + kIgtlHeaderSize, body.data(), body.size());
  return out;
}

}  // namespace romscope
