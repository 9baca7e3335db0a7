// libFuzzer target: arbitrary bytes through the NDI .rom tool-definition reader
// (core/ndi/rom_file.cpp).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either parses or throws InputError naming the source;
// - inputs are tried as given and with their checksum fixed (to reach the fields behind it);
// - what parses has 3 to 20 finite markers and a name, and a definition romscope can write
//   (makeRom) reads back to the same markers (float32, as the file stores them).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/input_error.h"
#include "core/ndi/rom_file.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

// Checks one input as given.
void fuzzRom(const std::vector<std::uint8_t>& bytes) {
  romscope::CarrierDefinition def;
  try {
    def = romscope::ndi::parseRom(bytes, "fuzz.rom");
  } catch (const romscope::InputError& e) {
    check(std::string_view(e.what()).substr(0, 10) == "fuzz.rom: ");
    return;
  }
  check(bytes.size() >= romscope::ndi::kRomSize && bytes.size() <= 1024);
  check(def.markers_mm.size() >= 3 && def.markers_mm.size() <= 20);
  check(!def.name.empty());
  for (const auto& m : def.markers_mm) check(m.allFinite());

  // makeRom refuses collinear layouts and long part numbers: both are InputError
  std::vector<std::uint8_t> written;
  try {
    written = romscope::ndi::makeRom(def, def.name);
  } catch (const romscope::InputError&) {
    return;
  }
  check(written.size() == romscope::ndi::kRomSize);
  const romscope::CarrierDefinition back = romscope::ndi::parseRom(written, "back.rom");
  check(back.name == def.name);
  check(back.markers_mm.size() == def.markers_mm.size());
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i)
    check(back.markers_mm[i] == def.markers_mm[i]);
  (void)romscope::ndi::pvwrChunks(1, bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  fuzzRom(bytes);
  // again with the checksum (16-bit sum of bytes 6…751) made right, so that mutations reach the
  // fields behind it
  if (size >= romscope::ndi::kRomSize) {
    std::uint16_t sum = 0;
    for (std::size_t i = 6; i < romscope::ndi::kRomSize; ++i)
      sum = static_cast<std::uint16_t>(sum + bytes[i]);
    bytes[4] = static_cast<std::uint8_t>(sum & 0xFF);
    bytes[5] = static_cast<std::uint8_t>(sum >> 8);
    fuzzRom(bytes);
  }
  return 0;
}
