#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "render/plot/strip_chart.h"

using namespace romscope::plot;
using romscope::TimeSeries;  // core/acquisition/ring_buffer.h

namespace {
bool containsPoint(const std::vector<PlotPoint>& pts, float value, float x, float tol_x) {
  for (const PlotPoint& p : pts) {
    if (p.value == value && std::abs(p.x_px - x) <= tol_x) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("decimateMinMax keeps every column's extremes and caps points per column") {
  constexpr int kSamples = 10000;
  TimeSeries s(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double t = i * 1e-3;  // 10 s at 1 kHz
    double v = 40.0 * std::sin(t * 3.0) + 3.0 * std::sin(t * 211.0);
    if (i == 5003) v = 170.0;  // one-sample peak
    if (i == 7777) v = -95.0;  // one-sample dip
    s.push(t, v);
  }
  const int columns = 300;
  const float width = 300.0f;
  std::vector<PlotPoint> out;
  const ValueRange range = decimateMinMax(s, 0.0, 10.0, width, columns, 0.25, &out);
  CHECK(out.size() <= static_cast<std::size_t>(4 * columns));
  CHECK(out.size() >= static_cast<std::size_t>(columns));
  CHECK(range.max == doctest::Approx(170.0));
  CHECK(range.min == doctest::Approx(-95.0));
  const float px_per_s = width / 10.0f;
  CHECK(containsPoint(out, 170.0f, 5.003f * px_per_s, 1e-3f));
  CHECK(containsPoint(out, -95.0f, 7.777f * px_per_s, 1e-3f));
  // brute force: every column's min and max survive
  for (int c = 0; c < columns; ++c) {
    float lo = HUGE_VALF, hi = -HUGE_VALF;
    for (int i = 0; i < kSamples; ++i) {
      const float x = static_cast<float>(s.time(static_cast<std::size_t>(i)) * px_per_s);
      if (static_cast<int>(std::floor(x)) != c) continue;
      lo = std::min(lo, static_cast<float>(s.value(static_cast<std::size_t>(i))));
      hi = std::max(hi, static_cast<float>(s.value(static_cast<std::size_t>(i))));
    }
    bool found_lo = false, found_hi = false;
    for (const PlotPoint& p : out) {
      if (static_cast<int>(std::floor(p.x_px)) != c) continue;
      found_lo |= p.value == lo;
      found_hi |= p.value == hi;
    }
    CHECK_MESSAGE(found_lo, "column ", c);
    CHECK_MESSAGE(found_hi, "column ", c);
  }
  // x stays monotonic (min/max emitted in time order)
  for (std::size_t i = 1; i < out.size(); ++i) CHECK(out[i].x_px >= out[i - 1].x_px);
}

TEST_CASE("decimateMinMax passes sparse data through and adds edge samples") {
  TimeSeries s(100);
  for (int i = 0; i < 20; ++i) s.push(i * 1.0, i * 2.0);  // t = 0 … 19
  std::vector<PlotPoint> out;
  decimateMinMax(s, 5.0, 14.0, 900.0f, 900, 10.0, &out);
  // 10 samples inside [5, 14] plus one on each side
  REQUIRE(out.size() == 12);
  CHECK(out.front().value == 8.0f);
  CHECK(out.front().x_px == doctest::Approx(-100.0));
  CHECK(out.back().value == 30.0f);
  CHECK(out[1].x_px == doctest::Approx(0.0));
}

TEST_CASE("decimateMinMax breaks the line at NaN samples and time gaps") {
  TimeSeries s(100);
  for (int i = 0; i < 10; ++i) s.push(i * 0.1, 1.0);
  s.pushGap(1.0);
  for (int i = 11; i < 20; ++i) s.push(i * 0.1, 2.0);
  for (int i = 30; i < 40; ++i) s.push(i * 0.1, 3.0);  // after 1.1 s without samples
  std::vector<PlotPoint> out;
  decimateMinMax(s, 0.0, 4.0, 4000.0f, 4000, 0.25, &out);
  int breaks = 0;
  for (const PlotPoint& p : out) breaks += std::isnan(p.value) ? 1 : 0;
  CHECK(breaks == 2);
  CHECK(out.size() == 29 + 2);
  CHECK_FALSE(std::isnan(out.front().value));
  CHECK_FALSE(std::isnan(out.back().value));
}

TEST_CASE("decimateMinMax of all-NaN or empty data yields nothing") {
  TimeSeries s(50);
  std::vector<PlotPoint> out{{1, 2}};
  ValueRange r = decimateMinMax(s, 0.0, 1.0, 100.0f, 100, 0.25, &out);
  CHECK(out.empty());
  CHECK_FALSE(r.max >= r.min);
  for (int i = 0; i < 50; ++i) s.pushGap(i * 0.01);
  r = decimateMinMax(s, 0.0, 1.0, 100.0f, 100, 0.25, &out);
  CHECK(out.empty());
  CHECK_FALSE(r.max >= r.min);
}

TEST_CASE("niceTickStep rounds up to 1, 2, 5 × 10^k") {
  CHECK(niceTickStep(0.3) == doctest::Approx(0.5));
  CHECK(niceTickStep(1.0) == doctest::Approx(1.0));
  CHECK(niceTickStep(2.1) == doctest::Approx(5.0));
  CHECK(niceTickStep(7.0) == doctest::Approx(10.0));
  CHECK(niceTickStep(18.0) == doctest::Approx(20.0));
  CHECK(niceTickStep(0.0) == 1.0);
}

TEST_CASE("autoYRange grows at once and shrinks only when far too large") {
  ValueRange r = autoYRange({0, 0}, {10, 90}, 10);
  CHECK(r.min <= 10);
  CHECK(r.max >= 90);
  const ValueRange first = r;
  r = autoYRange(r, {20, 80}, 10);  // inside and not too small: unchanged
  CHECK(r.min == first.min);
  CHECK(r.max == first.max);
  r = autoYRange(r, {20, 130}, 10);  // leaves the top: grows
  CHECK(r.max >= 130);
  r = autoYRange(r, {40, 50}, 10);  // 10 of ~130: shrinks around it
  CHECK(r.min <= 40);
  CHECK(r.max >= 50);
  CHECK(r.max - r.min < 40);
  const ValueRange still = autoYRange({-5, 5}, {0.1, 0.2}, 10);  // min extent: no zoom onto noise
  CHECK(still.max - still.min >= 10);
}
