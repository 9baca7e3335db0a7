// Tests core/geometry/euler.cpp (the scipy oracle is euler_scipy_oracle.py).
#include "core/geometry/euler.h"

#include <random>

#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "test_points.h"

using namespace romscope;

TEST_CASE("sequence parsing accepts the 12 sequences in several spellings") {
  CHECK(parseEulerSequence("ZYX")->name() == "ZYX");
  CHECK(parseEulerSequence("zxy")->name() == "ZXY");
  CHECK(parseEulerSequence("Z-X'-Y''")->name() == "ZXY");
  CHECK(parseEulerSequence("YXY")->proper());
  CHECK_FALSE(parseEulerSequence("ZZY"));
  CHECK_FALSE(parseEulerSequence("XYYX"));
  CHECK_FALSE(parseEulerSequence("ABC"));
  CHECK_FALSE(parseEulerSequence(""));
  CHECK_FALSE(parseEulerSequence("XY"));
  CHECK(allEulerSequences().size() == 12);
}

TEST_CASE("ZYX means R = Rz(a1) Ry(a2) Rx(a3) about the moving axes") {
  const auto seq = *parseEulerSequence("ZYX");
  const Eigen::Vector3d a(0.3, -0.2, 0.7);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).matrix();
  CHECK((composeEuler(seq, a) - expected).norm() < 1e-15);
  CHECK((decomposeEuler(expected, seq).rad - a).norm() < 1e-14);
}

TEST_CASE("decompose inverts compose for all 12 sequences over their ranges") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-179.9, 180.0);
  for (const auto& seq : allEulerSequences()) {
    std::uniform_real_distribution<double> mid(seq.proper() ? 0.1 : -89.9,
                                               seq.proper() ? 179.9 : 89.9);
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector3d a = Eigen::Vector3d(u(rng), mid(rng), u(rng)) * kRadPerDeg;
      const EulerAngles e = decomposeEuler(composeEuler(seq, a), seq);
      CHECK_FALSE(e.gimbal_lock);
      CHECK((e.rad - a).norm() < 1e-9);
    }
  }
}

TEST_CASE("ranges: a1, a3 in (-180, 180], a2 in [-90, 90] or [0, 180]") {
  std::mt19937 rng(9);
  for (const auto& seq : allEulerSequences()) {
    for (int k = 0; k < 300; ++k) {
      const Eigen::Matrix3d R = test::randomRotation(rng);
      const EulerAngles e = decomposeEuler(R, seq);
      const Eigen::Vector3d d = e.deg();
      CHECK(d[0] > -180.0);
      CHECK(d[0] <= 180.0);
      CHECK(d[2] > -180.0);
      CHECK(d[2] <= 180.0);
      if (seq.proper()) {
        CHECK(d[1] >= 0.0);
        CHECK(d[1] <= 180.0);
      } else {
        CHECK(d[1] >= -90.0);
        CHECK(d[1] <= 90.0);
      }
      CHECK((composeEuler(seq, e.rad) - R).norm() < 1e-12);
    }
  }
  // exactly 180° about the first axis comes out as +180, never −180
  const auto zyx = *parseEulerSequence("ZYX");
  CHECK(decomposeEuler(axisRotation(2, kPi), zyx).deg()[0] == doctest::Approx(180.0));
  CHECK(decomposeEuler(axisRotation(2, -kPi), zyx).deg()[0] == doctest::Approx(180.0));
}

TEST_CASE("gimbal lock: a3 = 0, a1 carries the rotation, the frame is flagged") {
  for (const auto& seq : allEulerSequences()) {
    const double lock = seq.proper() ? 0.0 : kPi / 2;
    const Eigen::Vector3d a(0.4, lock, 0.3);
    const EulerAngles e = decomposeEuler(composeEuler(seq, a), seq);
    CHECK(e.gimbal_lock);
    CHECK(e.rad[2] == 0.0);
    CHECK((composeEuler(seq, e.rad) - composeEuler(seq, a)).norm() < 1e-12);
    // proper Euler at a2 = 0: Ri(a1)·Ri(a3) = Ri(a1 + a3)
    if (seq.proper()) CHECK(e.rad[0] == doctest::Approx(0.7));
    // one tenth of a degree away the frame is not locked and the margin says how far
    const EulerAngles near = decomposeEuler(
        composeEuler(seq,
                     Eigen::Vector3d(0.4, lock + (seq.proper() ? 1 : -1) * 0.1 * kRadPerDeg, 0.3)),
        seq);
    CHECK_FALSE(near.gimbal_lock);
    CHECK(near.singularity_margin_rad * kDegPerRad == doctest::Approx(0.1).epsilon(1e-6));
  }
}

TEST_CASE("rate matrix maps angle rates to the body angular velocity") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (const auto& seq : allEulerSequences()) {
    Eigen::Vector3d a(u(rng), u(rng), u(rng));
    if (seq.proper()) a[1] = std::abs(a[1]) + 0.2;
    const Eigen::Vector3d rate(0.3, -0.2, 0.5);
    const double h = 1e-6;
    const Eigen::Matrix3d R0 = composeEuler(seq, a);
    const Eigen::Matrix3d R1 = composeEuler(seq, a + rate * h);
    const Eigen::Vector3d omega = logSO3(R0.transpose() * R1) / h;
    CHECK((eulerRateMatrix(seq, a) * rate - omega).norm() < 1e-5);
  }
}
