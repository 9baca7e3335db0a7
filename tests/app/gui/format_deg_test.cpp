// The visualiser's degree text (app/gui/panels.h formatDeg) is the core's signed form
// (core/io/angle_text.h, whose rule tests/core/io/angle_text_test.cpp checks): U+2212 for a minus,
// a value that rounds to zero as +0, an em dash for what is not a number.
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "app/gui/panels.h"
#include "core/io/angle_text.h"

using romscope::app::formatDeg;

TEST_CASE("formatDeg writes the core's signed degrees, one decimal unless told") {
  for (const double v : {12.34, -12.34, -0.3, -0.04, -0.6, -14.5, 135.3, std::nan("")}) {
    CHECK(formatDeg(v) == romscope::signedDegreesText(v, 1));
    CHECK(formatDeg(v, 0) == romscope::signedDegreesText(v, 0));
  }
  // a ROM whose minimum is -0.3 read "ROM -0° – +135°" in presentation mode
  CHECK(formatDeg(-0.3, 0) == "+0\xC2\xB0");
  CHECK(formatDeg(-12.34) ==
        "\xE2\x88\x92"
        "12.3\xC2\xB0");
}
