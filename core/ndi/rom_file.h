#pragma once
// NDI tool definition (.rom, "virtual SROM") files: read the marker geometry out of one, and
// write a valid one from a carrier definition so the Polaris itself can track a carrier
// (layout in docs/combined-api.md §3.4: 752 bytes, "NDI" magic, 16-bit checksum of bytes 6…end,
// marker count at 28, marker positions from byte 72).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/tracking/carrier.h"

namespace romscope::ndi {

inline constexpr std::size_t kRomSize = 752;

// Throws InputError (core/io/input_error.h) naming the source for a bad magic, size, checksum
// or marker count.
CarrierDefinition parseRom(const std::vector<std::uint8_t>& bytes, const std::string& source);
CarrierDefinition loadRom(const std::filesystem::path& path);
std::vector<std::uint8_t> makeRom(const CarrierDefinition& carrier, const std::string& part_number);
// PVWR chunks for a file: "hhAAAA<128 hex>" parameter strings, 64 bytes each, zero padded.
std::vector<std::string> pvwrChunks(std::uint8_t handle, const std::vector<std::uint8_t>& rom);

}  // namespace romscope::ndi
