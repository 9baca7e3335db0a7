#include "core/calibration/pivot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"

namespace romscope {
namespace {

constexpr double kRotationTolerance = 1e-5;  // max |RᵀR − I| accepted as a rotation
constexpr double kOutlierSd = 3.0;
// Residuals under this are never outliers: on exact data 3·rms is round-off and would cut at
// random.
constexpr double kOutlierFloorMm = 1e-6;
// A uniform sweep over [−a, a] has SD a/√3, so 2√3·SD reads as its full range 2a.
const double kSdToRange = 2.0 * std::sqrt(3.0);

std::string num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void checkPoses(std::span<const PoseSample> poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseSample& p = poses[i];
    const std::string frame = "pivot calibration: pointer frame " + std::to_string(i);
    if (!p.R.allFinite() || !p.o_mm.allFinite())
      throw CalibrationError(frame + " has a non-finite pose");
    const double off = (p.R.transpose() * p.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (off > kRotationTolerance || p.R.determinant() < 0)
      throw CalibrationError(frame + " is not a rotation (max |RᵀR − I| = " + num("%.2g", off) +
                             ")");
  }
}

void checkFrames(std::size_t n, const PivotLimits& limits, const char* what) {
  if (n < static_cast<std::size_t>(std::max(limits.min_frames, 0)))
    throw CalibrationError("pivot calibration: " + std::to_string(n) + " frames" + what +
                           "; at least " + std::to_string(limits.min_frames) + " are needed");
}

// See PivotResult::rotation_deg.
double rotationSpreadDeg(std::span<const PoseSample> poses, const std::vector<std::size_t>& kept) {
  std::vector<Eigen::Matrix3d> rotations;
  rotations.reserve(kept.size());
  for (std::size_t i : kept) rotations.push_back(poses[i].R);
  const Eigen::Matrix3d mean_t = meanRotation(rotations).transpose();
  std::vector<Eigen::Vector3d> w;
  w.reserve(kept.size());
  Eigen::Vector3d w_mean = Eigen::Vector3d::Zero();
  for (const auto& R : rotations) {
    w.push_back(logSO3(mean_t * R));
    w_mean += w.back();
  }
  w_mean /= static_cast<double>(w.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : w) cov += (v - w_mean) * (v - w_mean).transpose();
  cov /= static_cast<double>(w.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  return kSdToRange * std::sqrt(std::max(eig.eigenvalues()(1), 0.0)) * kDegPerRad;  // ascending
}

void checkRotation(double rotation_deg, const PivotLimits& limits) {
  if (!(rotation_deg >= limits.min_rotation_deg))
    throw CalibrationError(
        "pivot calibration: the pointer turned through " + num("%.1f", rotation_deg) +
        "° about its second axis; at least " + num("%.0f", limits.min_rotation_deg) +
        "° about two axes is needed (the tip offset along a single rotation axis cannot be "
        "found): tilt the pointer in a cone about the divot");
}

struct Fit {
  Eigen::Vector3d tip, pivot;
  std::vector<double> residual;  // ‖R_i t + p_i − pivot‖ per kept frame
  double rms = 0, max = 0;
};

Fit solveKept(std::span<const PoseSample> poses, const std::vector<std::size_t>& kept) {
  const auto n = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd A(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const PoseSample& p = poses[kept[static_cast<std::size_t>(k)]];
    A.block<3, 3>(3 * k, 0) = p.R;
    A.block<3, 3>(3 * k, 3) = -Eigen::Matrix3d::Identity();
    b.segment<3>(3 * k) = -p.o_mm;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd x = svd.solve(b);
  Fit f{x.head<3>(), x.tail<3>(), {}, 0, 0};
  double sum2 = 0;
  for (std::size_t i : kept) {
    const double e = (poses[i].R * f.tip + poses[i].o_mm - f.pivot).norm();
    f.residual.push_back(e);
    sum2 += e * e;
    f.max = std::max(f.max, e);
  }
  f.rms = std::sqrt(sum2 / static_cast<double>(kept.size()));
  return f;
}

}  // namespace

PivotResult solvePivot(std::span<const PoseSample> pointer, const PivotLimits& limits) {
  checkFrames(pointer.size(), limits, "");
  checkPoses(pointer);
  std::vector<std::size_t> kept(pointer.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  double rotation = rotationSpreadDeg(pointer, kept);
  checkRotation(rotation, limits);

  Fit fit = solveKept(pointer, kept);
  // The tip positions scatter about the pivot with SD = the RMS residual (3D); one rejection pass.
  const double limit = std::max(kOutlierSd * fit.rms, kOutlierFloorMm);
  std::vector<std::size_t> inliers;
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (fit.residual[k] <= limit) inliers.push_back(kept[k]);
  const int rejected = static_cast<int>(kept.size() - inliers.size());
  if (rejected > 0) {
    checkFrames(inliers.size(), limits, " left after outlier rejection");
    rotation = rotationSpreadDeg(pointer, inliers);
    checkRotation(rotation, limits);
    kept = std::move(inliers);
    fit = solveKept(pointer, kept);
  }

  PivotResult r;
  r.tip_mm = fit.tip;
  r.pivot_mm = fit.pivot;
  r.rms_mm = fit.rms;
  r.max_mm = fit.max;
  r.rotation_deg = rotation;
  r.frames = static_cast<int>(kept.size());
  r.rejected = rejected;
  return r;
}

}  // namespace romscope
