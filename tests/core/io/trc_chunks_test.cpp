// The TRC rows parsed in parallel chunks (core/io/trc_rows.h) give exactly what one thread gives:
// the same numbers to the bit, gaps, 0 0 0 samples, frame numbers and times; and a bad row
// anywhere (inside a chunk, a chunk's first row, a time that goes back across a chunk boundary)
// gives the same message and line as a parse from the top.
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/trc.h"
#include "input_error_capture.h"

using romscope::MarkerReadOptions;
using romscope::parseTrc;
using romscope::TrcData;

namespace {

// 600 rows of 3 markers (about 48 KB: up to 3 chunks of 16 KiB), with empty and NaN gaps, 0 0 0
// samples, blank lines and CRLF line ends here and there.
std::vector<std::string> rows() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-900, 900);
  std::vector<std::string> out;
  char cell[64];
  for (int f = 0; f < 600; ++f) {
    std::string r = std::to_string(f + 1) + "\t" + std::to_string(f / 60.0);
    for (int m = 0; m < 3; ++m) {
      if (f % 37 == m) {
        r += f % 2 ? "\t\t\t" : "\tNaN\tnan\tNaN";
      } else if (f % 53 == m) {
        r += "\t0\t0\t0";
      } else {
        for (int a = 0; a < 3; ++a) {
          std::snprintf(cell, sizeof cell, "\t%.6f", u(rng));
          r += cell;
        }
      }
    }
    if (f % 41 == 0) r += "\r";
    out.push_back(r);
    if (f % 97 == 0) out.push_back("  ");  // a blank line between rows
  }
  return out;
}

std::string text(const std::vector<std::string>& body) {
  std::string s =
      "PathFileType\t4\t(X/Y/Z)\tc.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
      "60\t60\t600\t3\tmm\nFrame#"
      "\tTime\ta\t\t\tb\t\t\tc\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\n"
      "\n";
  for (const std::string& r : body) s += r + "\n";
  return s;
}

TrcData parse(const std::string& t, unsigned threads) {
  MarkerReadOptions o;
  o.threads = threads;
  return parseTrc(t, "c.trc", o);
}

// Bit for bit: NaN where NaN, every other value identical.
bool sameData(const TrcData& a, const TrcData& b) {
  if (a.frame_numbers != b.frame_numbers || a.times_s != b.times_s || a.zero_gaps != b.zero_gaps ||
      a.coords_mm.size() != b.coords_mm.size())
    return false;
  return std::memcmp(a.coords_mm.data(), b.coords_mm.data(), a.coords_mm.size() * 8) == 0;
}

std::string errorWith(const std::string& t, unsigned threads) {
  return romscope::test::errorOf([&] { parse(t, threads); });
}

}  // namespace

TEST_CASE("TRC rows parsed on 2, 3 or 8 threads are those parsed on one, to the bit") {
  const std::string t = text(rows());
  const TrcData one = parse(t, 1);
  REQUIRE(one.frameCount() == 600);
  CHECK(one.zero_gaps > 0);
  CHECK(std::isnan(one.marker(0, 0)[0]));  // f % 37 == 0: marker 0 NaN
  for (unsigned threads : {2u, 3u, 8u}) {
    CAPTURE(threads);
    CHECK(sameData(parse(t, threads), one));
  }
}

TEST_CASE("a bad row anywhere gives the message and line that one thread gives") {
  const std::vector<std::string> good = rows();
  std::size_t checked = 0;
  for (std::size_t i = 1; i < good.size(); ++i) {           // so every chunk's first row too
    if (good[i].find('\t') == std::string::npos) continue;  // a blank line
    std::vector<std::string> bad = good;
    const std::string frame = bad[i].substr(0, bad[i].find('\t'));
    switch (i % 3 == 0 ? (i / 3) % 4 : 0) {
      case 0:  // a time that does not increase (also on a chunk's first row)
        bad[i] = frame + "\t0" + bad[i].substr(bad[i].find('\t', frame.size() + 1));
        break;
      case 1:  // a bad coordinate after a good time
        bad[i] += "x";
        break;
      case 2:  // a bad frame number on a row whose time also goes back
        bad[i] = "f\t0" + bad[i].substr(bad[i].find('\t', frame.size() + 1));
        break;
      default:  // a row of the wrong width
        bad[i] += "\t1";
        break;
    }
    const std::string t = text(bad);
    const std::string want = errorWith(t, 1);
    REQUIRE(!want.empty());
    CAPTURE(i);
    CHECK(errorWith(t, 3) == want);
    CHECK(errorWith(t, 8) == want);
    ++checked;
  }
  CHECK(checked > 550);
}
