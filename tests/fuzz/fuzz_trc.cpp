// libFuzzer target: arbitrary text through the TRC reader (core/io/trc_read.cpp).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either parses or throws InputError naming the source;
// - the result is consistent (one time and frame number per row, three coordinates per frame and
//   marker, every sample a gap or finite and within 1e6 mm, times increasing);
// - what parses writes (formatTrc) and reads back to the same labels, frames, times and gaps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/io/input_error.h"
#include "core/io/trc.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

// The writer keeps six decimals: a sample whose three coordinates all round to 0 reads back as
// the 0 0 0 gap.
bool roundsToZero(const double* p) {
  return std::fabs(p[0]) < 5e-7 && std::fabs(p[1]) < 5e-7 && std::fabs(p[2]) < 5e-7;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  romscope::TrcData d;
  try {
    d = romscope::parseTrc(text, "fuzz.trc");
  } catch (const romscope::InputError& e) {
    check(std::string_view(e.what()).substr(0, 9) == "fuzz.trc:");
    return 0;
  }
  const std::size_t frames = d.frameCount(), markers = d.markerCount();
  check(d.frame_numbers.size() == frames);
  check(d.coords_mm.size() == frames * markers * 3);
  check(std::isfinite(d.data_rate_hz) && d.data_rate_hz > 0);
  check(std::isfinite(d.camera_rate_hz) && d.camera_rate_hz > 0);
  for (std::size_t f = 1; f < frames; ++f) check(d.times_s[f] > d.times_s[f - 1]);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t m = 0; m < markers; ++m) {
      const double* p = d.marker(f, m);
      const bool gap = std::isnan(p[0]);
      for (int a = 0; a < 3; ++a) {
        check(std::isnan(p[a]) == gap);
        check(gap || std::fabs(p[a]) <= 1e6);
      }
    }
  }
  for (std::size_t m = 0; m < markers; ++m) check(d.findLabel(d.labels[m]) == m);

  const romscope::TrcData back = romscope::parseTrc(romscope::formatTrc(d, "back.trc"), "back.trc");
  check(back.labels == d.labels);
  check(back.frame_numbers == d.frame_numbers);
  check(back.times_s == d.times_s);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t m = 0; m < markers; ++m) {
      const double* p = d.marker(f, m);
      const double* q = back.marker(f, m);
      if (std::isnan(p[0]) || roundsToZero(p)) {
        check(std::isnan(q[0]) || roundsToZero(p));
        continue;
      }
      for (int a = 0; a < 3; ++a) check(std::fabs(p[a] - q[a]) <= 5.1e-7);
    }
  }
  return 0;
}
