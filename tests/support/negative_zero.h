#pragma once
// showsNegativeZero(text): whether text a person reads writes a number that rounds to zero with a
// minus ("-0", "-0.0", "−0°" with U+2212) — the report, measure's live line and the summaries
// write such a value as zero (core/io/angle_text.h). "-05" of a date, "-0.02" and "-10" are not.
#include <regex>
#include <string>

namespace romscope::test {

inline bool showsNegativeZero(const std::string& text) {
  static const std::regex kNegativeZero("(^|[^0-9A-Za-z])(-|\xE2\x88\x92)0(\\.0+)?(?![0-9.])");
  return std::regex_search(text, kNegativeZero);
}

}  // namespace romscope::test
