// libFuzzer target: arbitrary bytes through the C3D reader (core/io/c3d_read.cpp, c3d_params.cpp).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either parses or throws InputError naming the source;
// - the result is consistent (coordinates per frame and marker) and never larger than the input
//   allows, and what parses writes and reads back to the same labels, frames and gaps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/io/c3d.h"
#include "core/io/input_error.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  romscope::TrcData d;
  try {
    d = romscope::parseC3d(bytes, "fuzz.c3d");
  } catch (const romscope::InputError& e) {
    check(std::string_view(e.what()).substr(0, 10) == "fuzz.c3d: ");
    return 0;
  }
  check(d.coords_mm.size() == d.frameCount() * d.markerCount() * 3);
  check(d.frame_numbers.size() == d.frameCount());
  check(d.markerCount() <= 65535);
  // 3D data takes at least 8 bytes per point and frame in the file
  check(d.markerCount() == 0 || d.frameCount() * d.markerCount() * 8 <= size);
  if (d.frameCount() * d.markerCount() > 1000000) return 0;
  std::string written;
  try {
    written = romscope::formatC3d(d, "back.c3d");
  } catch (const romscope::InputError&) {
    return 0;  // e.g. 65535 labels need more than the 255 parameter blocks a file can have
  }
  const romscope::TrcData back = romscope::parseC3d(written, "back.c3d");
  check(back.labels == d.labels);
  check(back.frameCount() == d.frameCount());
  for (std::size_t i = 0; i < d.frameCount() * d.markerCount(); ++i) {
    check(std::isnan(d.coords_mm[i * 3]) == std::isnan(back.coords_mm[i * 3]));
  }
  return 0;
}
