#pragma once
// How an angle is written for a person: one rule for the visualiser, the PDF report, the terminal
// lines and the command summaries. Each form rounds the way printf's "%.*f" does (the double's
// exact value, a tie to even: 0.5 at 0 decimals is "0", 1.5 is "2", -14.5 is "-14") and signs
// the number it shows, so a value that rounds to zero reads as zero, never "-0" or "-0.0". What is
// not a number (NaN, ±inf) reads as an em dash. Machine-read columns (CSV, TRC) are not written
// here: they keep writeFixed (core/io/fixed_text.h), whose "-0.0" a program reads back exactly.
#include <string>

namespace romscope {

inline constexpr int kMaxAngleDecimals = 9;  // more is clamped: no angle is known that well

// "+12.3°", "−12.3°" with U+2212 (it reads better than a hyphen in large type), "+0°" for -0.3 at
// 0 decimals; "—" for NaN / inf. The visualiser's form.
std::string signedDegreesText(double deg, int decimals = 1);

// "+12.3", "-12.3" with an ASCII hyphen, "+0.0" for -0.04: terminal lines and text summaries,
// without the unit. Right-aligned in `width` characters (printf's "%+*.*f") where width > 0.
std::string signedNumberText(double value, int decimals = 1, int width = 0);

// "12.3", "-12.3", "0.0" for -0.04: a report table's or a summary's number, without the unit.
// Right-aligned in `width` characters (printf's "%*.*f") where width > 0.
std::string numberText(double value, int decimals = 1, int width = 0);

}  // namespace romscope
