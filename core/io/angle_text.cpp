#include "core/io/angle_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace romscope {
namespace {

constexpr std::string_view kEmDash = "\xE2\x80\x94";
constexpr std::string_view kUnicodeMinus = "\xE2\x88\x92";

// The digits of |value| as printf rounds them, and whether the value shown is below zero: a
// value whose digits are all zeros is shown as zero, whatever the sign of what was measured.
struct ShownNumber {
  std::string digits;
  bool negative = false;
};

ShownNumber shown(double value, int decimals) {
  char buf[400];  // DBL_MAX has 309 digits before the point
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, kMaxAngleDecimals),
                std::abs(value));
  ShownNumber n{buf, false};
  n.negative = std::signbit(value) && n.digits.find_first_of("123456789") != std::string::npos;
  return n;
}

// Right-aligns text in `width` characters, counting a UTF-8 sequence as one.
std::string padded(std::string text, int width) {
  const auto chars = std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  });
  if (width > chars) text.insert(0, static_cast<std::size_t>(width - chars), ' ');
  return text;
}

}  // namespace

std::string signedDegreesText(double deg, int decimals) {
  if (!std::isfinite(deg)) return std::string(kEmDash);
  const ShownNumber n = shown(deg, decimals);
  return std::string(n.negative ? kUnicodeMinus : "+") + n.digits + "\xC2\xB0";
}

std::string signedNumberText(double value, int decimals, int width) {
  if (!std::isfinite(value)) return padded(std::string(kEmDash), width);
  const ShownNumber n = shown(value, decimals);
  return padded((n.negative ? "-" : "+") + n.digits, width);
}

std::string numberText(double value, int decimals, int width) {
  if (!std::isfinite(value)) return padded(std::string(kEmDash), width);
  const ShownNumber n = shown(value, decimals);
  return padded((n.negative ? "-" : "") + n.digits, width);
}

}  // namespace romscope
