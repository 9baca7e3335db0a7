// Tests core/exam/stillness.cpp: the one stillness rule of the neutral capture.
#include "core/exam/stillness.h"

#include <doctest/doctest.h>

#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"

using namespace romscope;

namespace {

Eigen::Matrix3d about(int axis, double deg) {
  return axisRotation(axis, deg * kRadPerDeg);
}

}  // namespace

TEST_CASE("a still window completes after window_s; motion over the limit restarts it") {
  StillnessWindow w({1.0, 1.5});
  using Step = StillnessWindow::Step;
  CHECK(w.progress(0) == 0);
  const Eigen::Matrix3d base = about(0, 30);
  CHECK(w.add(base, 10.0) == Step::Started);
  CHECK(w.motionDeg() == 0);
  CHECK(w.add(base * about(2, 1.0), 10.5) == Step::Continued);
  CHECK(w.motionDeg() == doctest::Approx(1.0));
  CHECK(w.progress(10.5) == doctest::Approx(0.5));
  // 2° from the window's first frame: over the limit, a new window from this frame
  CHECK(w.add(base * about(2, 2.0), 10.6) == Step::Restarted);
  CHECK(w.motionDeg() == 0);
  CHECK(w.progress(10.6) == 0);
  // measured from the new reference: 2.5° is 0.5° away
  CHECK(w.add(base * about(2, 2.5), 11.5) == Step::Continued);
  CHECK(w.motionDeg() == doctest::Approx(0.5));
  CHECK(w.progress(11.5) == doctest::Approx(0.9));
  CHECK(w.add(base * about(2, 3.0), 11.6) == Step::Complete);
  CHECK(w.progress(11.6) == 1.0);
  CHECK(w.progress(20.0) == 1.0);  // clamped
  w.reset();
  CHECK(w.progress(11.6) == 0);
  CHECK(w.add(base, 12.0) == Step::Started);
}

TEST_CASE("slow drift within the limit still completes; the limit is the window's reference") {
  StillnessWindow w({2.0, 1.5});
  using Step = StillnessWindow::Step;
  Step last = Step::Started;
  int restarts = 0;
  // 0.7°/s about one axis: 1.4° after 2 s, within the limit
  for (int i = 0; i <= 200; ++i) {
    last = w.add(about(1, 0.007 * i), 0.01 * i);
    if (last == Step::Restarted) ++restarts;
  }
  CHECK(restarts == 0);
  CHECK(last == Step::Complete);
  // 1°/s: over 1.5° after 1.5 s, so the window restarts and never completes in 2 s
  w.reset();
  restarts = 0;
  for (int i = 0; i <= 200; ++i) {
    last = w.add(about(1, 0.01 * i), 0.01 * i);
    if (last == Step::Restarted) ++restarts;
  }
  CHECK(restarts == 1);
  CHECK(last == Step::Continued);
}
