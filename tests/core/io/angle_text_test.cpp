// How an angle is written for a person (core/io/angle_text.h): printf's rounding, the sign of the
// number shown (never "-0"), U+2212 in the visualiser's form, an em dash for what is not a number.
#include "core/io/angle_text.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <doctest/doctest.h>

using romscope::numberText;
using romscope::signedDegreesText;
using romscope::signedNumberText;

namespace {

const std::string kMinus = "\xE2\x88\x92";  // U+2212
const std::string kDeg = "\xC2\xB0";
const std::string kEmDash = "\xE2\x80\x94";

std::string printfText(const char* format, double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, decimals, v);
  return buf;
}

}  // namespace

TEST_CASE("signedDegreesText signs the number it shows, with U+2212 for a minus") {
  CHECK(signedDegreesText(12.34) == "+12.3" + kDeg);
  CHECK(signedDegreesText(-12.34) == kMinus + "12.3" + kDeg);
  CHECK(signedDegreesText(135.3, 0) == "+135" + kDeg);
  CHECK(signedDegreesText(-0.6, 0) == kMinus + "1" + kDeg);
  CHECK(signedDegreesText(-0.05001, 1) == kMinus + "0.1" + kDeg);
}

TEST_CASE("a value that rounds to zero reads as zero, never as -0") {
  // a ROM whose minimum is -0.3 read "ROM -0° – +135°" in presentation mode
  CHECK(signedDegreesText(-0.3, 0) == "+0" + kDeg);
  CHECK(signedDegreesText(-0.4, 0) == "+0" + kDeg);
  CHECK(signedDegreesText(-0.04, 1) == "+0.0" + kDeg);
  CHECK(signedDegreesText(-0.0, 1) == "+0.0" + kDeg);
  CHECK(signedDegreesText(0.0, 0) == "+0" + kDeg);
  CHECK(signedNumberText(-0.04, 1) == "+0.0");
  CHECK(signedNumberText(-0.3, 0) == "+0");
  CHECK(numberText(-0.02, 1) == "0.0");
  CHECK(numberText(-0.004, 2) == "0.00");
  CHECK(numberText(-0.0, 0) == "0");
}

TEST_CASE("a tie rounds as printf rounds it: the double's exact value, an exact tie to even") {
  // -0.5 and 2.5 are exact ties: to the even neighbour, so -0.5 is shown as zero (and unsigned)
  CHECK(signedDegreesText(-0.5, 0) == "+0" + kDeg);
  CHECK(signedDegreesText(-1.5, 0) == kMinus + "2" + kDeg);
  CHECK(signedDegreesText(-14.5, 0) == kMinus + "14" + kDeg);
  CHECK(signedNumberText(2.5, 0) == "+2");
  CHECK(numberText(0.25, 1) == "0.2");
  CHECK(numberText(-0.05, 1) == "-0.1");  // -0.05 is a little more than 0.05 away from zero
  CHECK(numberText(0.35, 1) == "0.3");    // 0.35 is stored as 0.34999…
}

TEST_CASE("the minus is an ASCII hyphen in the terminal and table forms") {
  CHECK(signedNumberText(-12.34) == "-12.3");
  CHECK(signedNumberText(7.0, 2) == "+7.00");
  CHECK(numberText(-12.34) == "-12.3");
  CHECK(numberText(135.25, 2) == "135.25");
}

TEST_CASE("a width right-aligns the number as printf's field width does") {
  CHECK(numberText(7.214, 2, 8) == "    7.21");
  CHECK(numberText(-0.001, 2, 8) == "    0.00");  // printf: "   -0.00"
  CHECK(signedNumberText(-3.25, 1, 7) == "   -3.2");
  CHECK(signedNumberText(-0.01, 1, 7) == "   +0.0");
  CHECK(numberText(1234.5, 1, 3) == "1234.5");               // a field too narrow is not cut
  CHECK(numberText(std::nan(""), 1, 4) == "   " + kEmDash);  // the dash counts as one character
}

TEST_CASE("what is not a number reads as an em dash") {
  CHECK(signedDegreesText(std::nan("")) == kEmDash);
  CHECK(signedDegreesText(INFINITY, 0) == kEmDash);
  CHECK(signedNumberText(-INFINITY) == kEmDash);
  CHECK(numberText(std::nan("")) == kEmDash);
}

TEST_CASE("every value that does not round to zero is written byte for byte as printf writes it") {
  // the callers' outputs other than "-0" stay what "%.*f" / "%+.*f" / "%*.*f" wrote
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> deg(-200.0, 200.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = i % 4 == 0 ? std::round(deg(rng) * 20) / 20 : deg(rng);  // ties too
    for (int d = 0; d <= 3; ++d) {
      const std::string plain = printfText("%.*f", v, d);
      if (plain.find_first_of("123456789") == std::string::npos) continue;  // the -0 cases
      REQUIRE(numberText(v, d) == plain);
      REQUIRE(signedNumberText(v, d) == printfText("%+.*f", v, d));
      REQUIRE(numberText(v, d, 9) == printfText("%9.*f", v, d));
      REQUIRE(signedNumberText(v, d, 9) == printfText("%+9.*f", v, d));
    }
  }
}
