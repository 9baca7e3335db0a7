// libFuzzer target: arbitrary bytes through the .rsrec reader (core/io/recording.cpp,
// parseRecording: what readRecording does with the file's bytes).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either opens or throws InputError naming the source;
// - every frame kept fits the fixed record (tool and stray counts within their arrays) and came
//   from its own record, so there are never more frames than the bytes can hold.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string_view>

#include "core/io/input_error.h"
#include "core/io/recording.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

// marker, length, the fixed part of a frame (device_frame … strays_dropped) and the checksum
constexpr std::size_t kMinRecordBytes = 4 + 2 + (4 + 8 + 2 + 1 + 1 + 2) + 4;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  romscope::Recording rec;
  try {
    rec = romscope::parseRecording(std::span<const std::uint8_t>(data, size), "fuzz.rsrec");
  } catch (const romscope::InputError& e) {
    check(std::string_view(e.what()).substr(0, 12) == "fuzz.rsrec: ");
    return 0;
  }
  check(size >= 12);
  check(rec.frames.size() * kMinRecordBytes <= size - 12);
  check(rec.corrupt <= size);
  for (const romscope::TrackerFrame& f : rec.frames) {
    check(f.tool_count <= romscope::kMaxTools);
    check(f.stray_count <= romscope::kMaxStrays);
  }
  return 0;
}
