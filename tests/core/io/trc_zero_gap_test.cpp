// Tests core/io/trc_read.cpp: a sample written as exactly 0 0 0 is a gap (what converters that drop
// the C3D residual write), counted in TrcData::zero_gaps; any other sample with a zero stays real.
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/trc.h"

using romscope::parseTrc;
using romscope::TrcData;

namespace {

// A TRC file for the given labels and data rows (as trc_test.cpp builds them).
std::string trcText(const std::vector<std::string>& labels, const std::vector<std::string>& rows,
                    const std::string& units = "mm") {
  const std::string n = std::to_string(rows.size());
  std::string s = "PathFileType\t4\t(X/Y/Z)\tzero.trc\n";
  s += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
       "OrigNumFrames\n";
  s +=
      "60\t60\t" + n + "\t" + std::to_string(labels.size()) + "\t" + units + "\t60\t1\t" + n + "\n";
  s += "Frame#\tTime";
  for (const auto& l : labels) s += "\t" + l + "\t\t";
  s += "\n\t";
  for (std::size_t i = 1; i <= labels.size(); ++i) {
    const std::string k = std::to_string(i);
    s += "\tX" + k + "\tY" + k + "\tZ" + k;
  }
  s += "\n\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}

}  // namespace

TEST_CASE("0 0 0 is a gap and counted; 0 0 5 and other samples with zeros stay real points") {
  const TrcData t = parseTrc(trcText({"a", "b", "c"},
                                     {
                                         "1\t0\t0\t0\t0\t1\t2\t3\t0\t0\t5",
                                         "2\t0.016\t0.0\t-0\t0.000\t0\t0\t0\t5\t0\t0",
                                         "3\t0.033\t1\t2\t3\t0\t7\t0\t\t\t",
                                     }),
                             "zero.trc");
  REQUIRE(t.frameCount() == 3);
  CHECK_FALSE(t.present(0, 0));  // 0 0 0
  CHECK(t.present(0, 1));
  CHECK(t.present(0, 2));  // 0 0 5
  CHECK(t.marker(0, 2)[2] == 5.0);
  CHECK(t.marker(0, 2)[0] == 0.0);
  CHECK_FALSE(t.present(1, 0));  // "0.0 -0 0.000": the same numbers in other spellings
  CHECK_FALSE(t.present(1, 1));
  CHECK(t.present(1, 2));  // 5 0 0
  CHECK(t.present(2, 0));
  CHECK(t.present(2, 1));        // 0 7 0
  CHECK_FALSE(t.present(2, 2));  // an empty sample: a gap, but not a zero gap
  CHECK(t.zero_gaps == 3);
  for (int a = 0; a < 3; ++a) CHECK(std::isnan(t.marker(0, 0)[a]));
}

TEST_CASE("0 0 0 in metres or centimetres is a gap too; a tiny nonzero value is not") {
  const TrcData m =
      parseTrc(trcText({"a"}, {"1\t0\t0\t0\t0", "2\t0.016\t0\t0\t0.000001"}, "m"), "zero_m.trc");
  CHECK_FALSE(m.present(0, 0));
  CHECK(m.present(1, 0));
  CHECK(m.marker(1, 0)[2] == doctest::Approx(0.001));
  CHECK(m.zero_gaps == 1);
  const TrcData cm = parseTrc(trcText({"a"}, {"1\t0\t0\t0\t0"}, "cm"), "zero_cm.trc");
  CHECK_FALSE(cm.present(0, 0));
  CHECK(cm.zero_gaps == 1);
}

TEST_CASE("a file without 0 0 0 samples counts none; a gap is written back as empty cells") {
  TrcData t = parseTrc(trcText({"a", "b"}, {"1\t0\t0\t0\t0\t1\t2\t3", "2\t0.016\t4\t5\t6\t\t\t"}),
                       "zero.trc");
  CHECK(t.zero_gaps == 1);
  const TrcData back = parseTrc(romscope::formatTrc(t, "back.trc"), "back.trc");
  CHECK_FALSE(back.present(0, 0));
  CHECK_FALSE(back.present(1, 1));
  CHECK(back.present(0, 1));
  CHECK(back.zero_gaps == 0);  // written as empty cells, not as 0 0 0
  const TrcData none = parseTrc(trcText({"a"}, {"1\t0\t1\t0\t0"}), "none.trc");
  CHECK(none.zero_gaps == 0);
  CHECK(none.present(0, 0));
}
