#pragma once
// Fixed-point text of a double, byte for byte what std::to_chars(…, chars_format::fixed, d) writes,
// about 5× faster for the values the CSV and TRC writers meet (|v| · 10^d < 2^53). The value is
// scaled and rounded as an integer; where the scaled value lies so near a tie that the rounding
// of the product could decide it, the exact std::to_chars is used instead.
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace romscope {

inline constexpr int kMaxFastDecimals = 9;
// the most characters writeFixed writes: "-", 309 digits of DBL_MAX, ".", 17 decimals and spare
inline constexpr std::size_t kMaxFixedChars = 340;

// Writes v with `decimals` (0–17) digits after the point at p and returns the end: "-0.0000" for
// a tiny negative, "inf"/"-inf" and "nan" as std::to_chars spells them. p must have
// kMaxFixedChars of room.
inline char* writeFixed(char* p, double v, int decimals) {
  static constexpr std::array<double, kMaxFastDecimals + 1> kScale = {1e0, 1e1, 1e2, 1e3, 1e4,
                                                                      1e5, 1e6, 1e7, 1e8, 1e9};
  if (decimals >= 0 && decimals <= kMaxFastDecimals && std::isfinite(v)) {
    const double scaled = std::abs(v) * kScale[static_cast<std::size_t>(decimals)];
    if (scaled < 0x1p52) {
      const double whole = std::nearbyint(scaled);
      // the product's rounding error is ≤ scaled·2⁻⁵³; keep clear of a tie by 8× that
      if (std::abs(std::abs(scaled - whole) - 0.5) > scaled * 0x1p-50) {
        auto n = static_cast<std::uint64_t>(whole);
        if (std::signbit(v)) *p++ = '-';
        std::uint64_t integer = n;
        for (int k = 0; k < decimals; ++k) integer /= 10;
        int digits = 1;
        for (std::uint64_t t = integer; t >= 10; t /= 10) ++digits;
        char* end = p + digits + (decimals > 0 ? decimals + 1 : 0);
        char* q = end;
        for (int k = 0; k < decimals; ++k, n /= 10) *--q = static_cast<char>('0' + n % 10);
        if (decimals > 0) *--q = '.';
        do {
          *--q = static_cast<char>('0' + n % 10);
          n /= 10;
        } while (n);
        return end;
      }
    }
  }
  return std::to_chars(p, p + kMaxFixedChars, v, std::chars_format::fixed, decimals).ptr;
}

inline void appendFixed(std::string& out, double v, int decimals) {
  char buf[kMaxFixedChars];
  out.append(buf, writeFixed(buf, v, decimals));
}

}  // namespace romscope
