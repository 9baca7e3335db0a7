// appendFixed (core/io/fixed_text.h) writes exactly what std::to_chars(fixed, d) writes: random
// values over every magnitude the writers meet, exact binary ties (…5 in the first dropped digit,
// where the rounding is to even), values one ulp either side of a tie, signed zeros and tiny
// negatives, carries into a new digit, and the values it hands to std::to_chars.
#include "core/io/fixed_text.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <doctest/doctest.h>

using romscope::appendFixed;

namespace {

std::string reference(double v, int decimals) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string fast(double v, int decimals) {
  std::string out = "x";  // appends, never replaces
  appendFixed(out, v, decimals);
  return out.substr(1);
}

int mismatches(double v) {
  int bad = 0;
  for (int d = 0; d <= 10; ++d) {
    const std::string want = reference(v, d), got = fast(v, d);
    if (want != got) {
      ++bad;
      if (bad == 1)
        MESSAGE("v=" << reference(v, 25) << " d=" << d << ": " << got << " vs " << want);
    }
  }
  return bad;
}

}  // namespace

TEST_CASE("appendFixed equals std::to_chars on random values of every magnitude") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-14, 17);
  int bad = 0;
  for (int i = 0; i < 200000; ++i) bad += mismatches(std::ldexp(mantissa(rng), exponent(rng) * 3));
  CHECK(bad == 0);
}

TEST_CASE("appendFixed equals std::to_chars at ties and beside them") {
  int bad = 0;
  // k / 2^j has a finite binary expansion: with j ≥ d+1 many of them end in 5 at digit d+1
  for (int j = 1; j <= 14; ++j)
    for (long k = -3000; k <= 3000; ++k) {
      const double tie = std::ldexp(static_cast<double>(k), -j);
      bad += mismatches(tie);
      bad += mismatches(std::nextafter(tie, 1e300));
      bad += mismatches(std::nextafter(tie, -1e300));
    }
  // decimal ties that are not binary ones: 0.00005, 1.23445, 120.57005 …
  for (double v : {0.00005, 1.23445, 120.57005, 0.5, 2.5, 1e-4 / 2, 9.99995, 0.99995, 89.99995})
    for (double s : {1.0, -1.0}) {
      bad += mismatches(s * v);
      bad += mismatches(std::nextafter(s * v, 0.0));
      bad += mismatches(std::nextafter(s * v, s * 1e300));
    }
  CHECK(bad == 0);
}

TEST_CASE("appendFixed: zeros, tiny negatives, carries, large and special values") {
  CHECK(fast(0.0, 4) == "0.0000");
  CHECK(fast(-0.0, 4) == reference(-0.0, 4));
  CHECK(fast(-0.00001, 4) == reference(-0.00001, 4));
  CHECK(fast(9.99996, 4) == "10.0000");
  CHECK(fast(-999.99999, 4) == "-1000.0000");
  CHECK(fast(120.57, 0) == "121");
  CHECK(fast(0x1p52, 2) == reference(0x1p52, 2));
  CHECK(fast(1e300, 4) == reference(1e300, 4));
  CHECK(fast(std::numeric_limits<double>::infinity(), 4) == "inf");
  CHECK(fast(-std::numeric_limits<double>::infinity(), 4) == "-inf");
  CHECK(fast(std::numeric_limits<double>::quiet_NaN(), 4) ==
        reference(std::numeric_limits<double>::quiet_NaN(), 4));
  CHECK(fast(std::numeric_limits<double>::denorm_min(), 6) == "0.000000");
  CHECK(mismatches(std::numeric_limits<double>::max()) == 0);
}
