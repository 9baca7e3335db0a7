#pragma once
// SHA-256 (FIPS 180-4) of files that a result depends on, so a record can name exactly which.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace romscope {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  std::string hexDigest();  // finishes; 64 lower-case hex digits

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buffer_[64];
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;
};

std::string sha256Hex(std::string_view data);
// Throws InputError naming the file when it cannot be read.
std::string sha256File(const std::filesystem::path& path);

}  // namespace romscope
