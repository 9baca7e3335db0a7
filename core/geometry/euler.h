#pragma once
// Euler/Cardan angles for the 12 intrinsic sequences (docs/architecture.md §5.1).
//
// A sequence is three axis letters applied left to right about the moving axes:
// "ZYX" means R = Rz(a1)·Ry(a2)·Rx(a3). Ranges: a1, a3 in (−180°, 180°]; a2 in [−90°, 90°]
// (Cardan) or [0°, 180°] (proper Euler). At gimbal lock a3 = 0, a1 carries the whole rotation and
// the result is flagged. Same numbers as scipy's Rotation.as_euler(upper-case sequence).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace romscope {

struct EulerSequence {
  std::array<int, 3> axes{2, 1, 0};  // 0 = X, 1 = Y, 2 = Z
  bool proper() const { return axes[0] == axes[2]; }
  std::string name() const;  // e.g. "ZYX"
};

// Accepts "ZYX", "zyx", "Z-Y-X", "ZY'X''"; nullopt for anything else.
std::optional<EulerSequence> parseEulerSequence(std::string_view text);
// Every sequence, Cardan first: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ.
const std::array<EulerSequence, 12>& allEulerSequences();

// |a2 − singular value| below this (rad) counts as gimbal lock (scipy uses the same 1e-7).
inline constexpr double kGimbalLockTolerance = 1e-7;

struct EulerAngles {
  Eigen::Vector3d rad = Eigen::Vector3d::Zero();  // a1, a2, a3
  bool gimbal_lock = false;
  double singularity_margin_rad = 0;  // distance of a2 from its nearest singular value
  Eigen::Vector3d deg() const;
};

Eigen::Matrix3d axisRotation(int axis, double angle_rad);
Eigen::Matrix3d composeEuler(const EulerSequence& sequence, const Eigen::Vector3d& angles_rad);
EulerAngles decomposeEuler(const Eigen::Matrix3d& R, const EulerSequence& sequence);

// ω_body = M(a)·ȧ: columns are each angle's axis in the final (moving) frame. Used to carry a
// rotation covariance into angle covariances; singular exactly at gimbal lock.
Eigen::Matrix3d eulerRateMatrix(const EulerSequence& sequence, const Eigen::Vector3d& angles_rad);

}  // namespace romscope
