#include "core/geometry/euler.h"

#include <cctype>
#include <cmath>

#include <Eigen/Geometry>

#include "core/geometry/rotation.h"

namespace romscope {
namespace {

// (−π, π]: atan2 may return −π exactly; the contract's interval is open there.
double wrapHalfOpen(double a) {
  return a <= -kPi ? a + 2 * kPi : a;
}

// +1 when (a, b, c) is a cyclic permutation of (X, Y, Z), −1 otherwise.
double parity(int a, int b) {
  return ((b - a + 3) % 3) == 1 ? 1.0 : -1.0;
}

}  // namespace

std::string EulerSequence::name() const {
  std::string s;
  for (int a : axes) s.push_back(static_cast<char>('X' + a));
  return s;
}

std::optional<EulerSequence> parseEulerSequence(std::string_view text) {
  EulerSequence seq;
  int n = 0;
  for (char c : text) {
    const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (u == 'X' || u == 'Y' || u == 'Z') {
      if (n == 3) return std::nullopt;
      seq.axes[static_cast<std::size_t>(n++)] = u - 'X';
    } else if (c != '-' && c != '\'' && c != ' ') {
      return std::nullopt;
    }
  }
  if (n != 3 || seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) return std::nullopt;
  return seq;
}

const std::array<EulerSequence, 12>& allEulerSequences() {
  static const std::array<EulerSequence, 12> all = [] {
    std::array<EulerSequence, 12> out{};
    const char* names[12] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                             "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
    for (std::size_t i = 0; i < 12; ++i) out[i] = *parseEulerSequence(names[i]);
    return out;
  }();
  return all;
}

Eigen::Vector3d EulerAngles::deg() const {
  return rad * kDegPerRad;
}

Eigen::Matrix3d axisRotation(int axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

Eigen::Matrix3d composeEuler(const EulerSequence& s, const Eigen::Vector3d& a) {
  return axisRotation(s.axes[0], a[0]) * axisRotation(s.axes[1], a[1]) *
         axisRotation(s.axes[2], a[2]);
}

EulerAngles decomposeEuler(const Eigen::Matrix3d& R, const EulerSequence& seq) {
  const int i = seq.axes[0];
  const int j = seq.axes[1];
  EulerAngles out;
  if (!seq.proper()) {
    // Cardan R = Ri(a1)·Rj(a2)·Rk(a3): R[i][k] = s·sin a2, with s the parity of (i, j, k).
    const int k = seq.axes[2];
    const double s = parity(i, j);
    const double a2 = std::atan2(s * R(i, k), std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j)));
    const double margin = kPi / 2 - std::abs(a2);
    out.singularity_margin_rad = margin;
    if (margin < kGimbalLockTolerance) {
      // Ri(a1)·Rj(±90°)·e_j = Ri(a1)·e_j: column j gives a1 alone, a3 is set to 0.
      out.rad = {std::atan2(s * R(k, j), R(j, j)), a2, 0.0};
      out.gimbal_lock = true;
    } else {
      out.rad = {std::atan2(-s * R(j, k), R(k, k)), a2, std::atan2(-s * R(i, j), R(i, i))};
    }
  } else {
    // Proper Euler R = Ri(a1)·Rj(a2)·Ri(a3); m is the unused axis, s the parity of (i, j, m).
    const int m = 3 - i - j;
    const double s = parity(i, j);
    const double a2 = std::atan2(std::sqrt(R(i, j) * R(i, j) + R(i, m) * R(i, m)), R(i, i));
    const double margin = std::min(a2, kPi - a2);
    out.singularity_margin_rad = margin;
    if (margin < kGimbalLockTolerance) {
      out.rad = {std::atan2(s * R(m, j), R(j, j)), a2, 0.0};
      out.gimbal_lock = true;
    } else {
      out.rad = {std::atan2(R(j, i), -s * R(m, i)), a2, std::atan2(R(i, j), s * R(i, m))};
    }
  }
  out.rad[0] = wrapHalfOpen(out.rad[0]);
  out.rad[2] = wrapHalfOpen(out.rad[2]);
  if (out.rad[2] == 0.0) out.rad[2] = 0.0;  // no −0 in the output
  return out;
}

Eigen::Matrix3d eulerRateMatrix(const EulerSequence& seq, const Eigen::Vector3d& a) {
  // R = R1(a1)·R2(a2)·R3(a3); body rate ω = (R2·R3)ᵀ e1 ȧ1 + R3ᵀ e2 ȧ2 + e3 ȧ3.
  const Eigen::Matrix3d R2 = axisRotation(seq.axes[1], a[1]);
  const Eigen::Matrix3d R3 = axisRotation(seq.axes[2], a[2]);
  Eigen::Matrix3d M;
  M.col(0) = (R2 * R3).transpose() * Eigen::Vector3d::Unit(seq.axes[0]);
  M.col(1) = R3.transpose() * Eigen::Vector3d::Unit(seq.axes[1]);
  M.col(2) = Eigen::Vector3d::Unit(seq.axes[2]);
  return M;
}

}  // namespace romscope
