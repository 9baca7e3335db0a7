#include "core/acquisition/ring_buffer.h"

#include <cmath>

#include <doctest/doctest.h>

using romscope::RingBuffer;
using romscope::TimeSeries;

TEST_CASE("RingBuffer keeps the newest items oldest-first after wrapping") {
  RingBuffer<int> ring(4);
  CHECK(ring.empty());
  for (int i = 1; i <= 6; ++i) ring.push(i);
  REQUIRE(ring.size() == 4);
  CHECK(ring.capacity() == 4);
  CHECK(ring.full());
  for (std::size_t i = 0; i < 4; ++i) CHECK(ring[i] == static_cast<int>(i) + 3);
  CHECK(ring.front() == 3);
  CHECK(ring.back() == 6);
  ring.push(7);
  CHECK(ring.front() == 4);
  CHECK(ring.back() == 7);
  ring.clear();
  CHECK(ring.size() == 0);
  ring.push(9);
  CHECK(ring.front() == 9);
  CHECK(ring.size() == 1);
}

TEST_CASE("RingBuffer without capacity ignores pushes until given one") {
  RingBuffer<int> ring;
  ring.push(1);
  CHECK(ring.size() == 0);
  ring.setCapacity(2);
  ring.push(1);
  ring.push(2);
  ring.push(3);
  CHECK(ring.size() == 2);
  CHECK(ring[0] == 2);
}

TEST_CASE("TimeSeries capacity from duration and wrap-around order") {
  CHECK(TimeSeries::forDuration(60, 120).capacity() == 7200);
  TimeSeries s(100);
  for (int i = 0; i < 250; ++i) s.push(i * 0.01, i);
  REQUIRE(s.size() == 100);
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(s.value(i) == doctest::Approx(150.0 + static_cast<double>(i)));
    if (i > 0) CHECK(s.time(i) > s.time(i - 1));
  }
  CHECK(s.oldest().value == 150);
  CHECK(s.newest().value == 249);
}

TEST_CASE("TimeSeries lowerBound and nearest search the wrapped storage") {
  TimeSeries s(8);
  for (int i = 0; i < 13; ++i) s.push(i * 1.0, i);  // holds t = 5 … 12
  CHECK(s.lowerBound(-1.0) == 0);
  CHECK(s.lowerBound(5.0) == 0);
  CHECK(s.lowerBound(5.5) == 1);
  CHECK(s.lowerBound(9.0) == 4);
  CHECK(s.lowerBound(12.0) == 7);
  CHECK(s.lowerBound(12.1) == 8);
  CHECK(s.time(s.nearest(8.4)) == 8.0);
  CHECK(s.time(s.nearest(8.6)) == 9.0);
  CHECK(s.time(s.nearest(-3.0)) == 5.0);
  CHECK(s.time(s.nearest(99.0)) == 12.0);
  TimeSeries empty(4);
  CHECK(empty.lowerBound(1.0) == 0);
  CHECK(empty.nearest(1.0) == 0);
}

TEST_CASE("TimeSeries keeps NaN samples as gaps and restarts on a clock reset") {
  TimeSeries s(10);
  s.push(0.0, 1.0);
  s.pushGap(0.1);
  s.push(0.2, std::nan(""));
  s.push(0.3, 4.0);
  REQUIRE(s.size() == 4);
  CHECK(std::isnan(s.value(1)));
  CHECK(std::isnan(s.value(2)));
  CHECK(s.value(3) == 4.0);
  s.push(0.05, 7.0);  // earlier than the newest: the clock restarted
  REQUIRE(s.size() == 1);
  CHECK(s.value(0) == 7.0);
}
