#include "core/calibration/functional.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"

namespace romscope {
namespace {

// A pose whose R is further than this from orthonormal (max |RᵀR − I|) is not a rotation.
constexpr double kRotationTolerance = 1e-5;
constexpr std::size_t kSpanSamples = 256;

std::string num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void checkPoses(std::span<const PoseSample> poses, const char* which) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseSample& p = poses[i];
    const std::string frame = "functional trial: frame " + std::to_string(i) + " of the " + which;
    if (!p.R.allFinite() || !p.o_mm.allFinite())
      throw CalibrationError(frame + " carrier has a non-finite pose");
    const double off = (p.R.transpose() * p.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (off > kRotationTolerance || p.R.determinant() < 0)
      throw CalibrationError(
          frame + " carrier is not a rotation (max |RᵀR − I| = " + num("%.2g", off) + ")");
  }
}

void checkSpans(std::span<const PoseSample> proximal, std::span<const PoseSample> distal) {
  if (proximal.size() != distal.size())
    throw CalibrationError("functional trial: " + std::to_string(proximal.size()) +
                           " proximal poses but " + std::to_string(distal.size()) +
                           " distal poses; the two carriers need one pose each per frame");
}

// Frame count, finite rotations and enough motion; returns the motion span (deg).
double checkTrial(std::span<const PoseSample> proximal, std::span<const PoseSample> distal,
                  const FunctionalLimits& limits, const char* method, const char* movement) {
  checkSpans(proximal, distal);
  const auto n = static_cast<long long>(proximal.size());
  if (n < limits.min_frames)
    throw CalibrationError("functional trial: " + std::to_string(n) + " frames; " + method +
                           " needs at least " + std::to_string(limits.min_frames));
  checkPoses(proximal, "proximal");
  checkPoses(distal, "distal");
  const double span = motionSpanDeg(proximal, distal);
  if (!(span >= limits.min_motion_deg))
    throw CalibrationError("functional trial: the joint turned through " + num("%.1f", span) +
                           "°; " + method + " needs at least " +
                           num("%.0f", limits.min_motion_deg) + "° (" + movement + ")");
  return span;
}

struct System {
  Eigen::MatrixXd A;  // 3N×6: [R_p,i  −R_d,i]
  Eigen::VectorXd b;  // 3N:   o_d,i − o_p,i
};

System buildSystem(std::span<const PoseSample> proximal, std::span<const PoseSample> distal) {
  const auto n = static_cast<Eigen::Index>(proximal.size());
  System s{Eigen::MatrixXd(3 * n, 6), Eigen::VectorXd(3 * n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const PoseSample& p = proximal[static_cast<std::size_t>(i)];
    const PoseSample& d = distal[static_cast<std::size_t>(i)];
    s.A.block<3, 3>(3 * i, 0) = p.R;
    s.A.block<3, 3>(3 * i, 3) = -d.R;
    s.b.segment<3>(3 * i) = d.o_mm - p.o_mm;
  }
  return s;
}

using Svd = Eigen::JacobiSVD<Eigen::MatrixXd>;

// Σ_{i<rank} v_i u_iᵀb / s_i: the pseudo-inverse solution keeping the first `rank` singular values.
Eigen::Matrix<double, 6, 1> truncatedSolve(const Svd& svd, const Eigen::VectorXd& b, int rank) {
  const Eigen::VectorXd ub = svd.matrixU().transpose() * b;
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < rank; ++i) x += svd.matrixV().col(i) * (ub(i) / svd.singularValues()(i));
  return x;
}

}  // namespace

double motionSpanDeg(std::span<const PoseSample> proximal, std::span<const PoseSample> distal) {
  checkSpans(proximal, distal);
  const std::size_t n = proximal.size();
  if (n < 2) return 0.0;
  const std::size_t m = std::min(n, kSpanSamples);
  std::vector<Eigen::Matrix3d> rel(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k * (n - 1) / (m - 1);  // first and last frame always included
    rel[k] = proximal[i].R.transpose() * distal[i].R;
  }
  double best = 0.0;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      best = std::max(best, rotationAngleBetween(rel[a], rel[b]));
  return best * kDegPerRad;
}

ScoreResult solveScore(std::span<const PoseSample> proximal, std::span<const PoseSample> distal,
                       const FunctionalLimits& limits) {
  ScoreResult r;
  r.motion_deg = checkTrial(proximal, distal, limits, "SCoRE", "a star-arc or circles of the limb");
  r.frames = static_cast<int>(proximal.size());
  const System sys = buildSystem(proximal, distal);
  const Svd svd(sys.A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();  // descending
  r.singular_ratio = s(0) > 0 ? s(5) / s(0) : 0.0;
  // The ratio depends only on the relative rotations: s_min = 0 exactly for rotation about one
  // axis, where the centre can slide along that axis (rank 5; SARA's case).
  if (!(r.singular_ratio >= limits.min_singular_ratio))
    throw CalibrationError(
        "functional trial: SCoRE singular-value ratio s_min/s_max = " +
        num("%.2g", r.singular_ratio) + " (limit " + num("%.2g", limits.min_singular_ratio) +
        "): the joint turned about a single axis (or nearly), and a hinge-like motion cannot "
        "locate a ball-joint centre; move the joint about two axes (a star-arc or circles of the "
        "limb)");
  const Eigen::Matrix<double, 6, 1> x = truncatedSolve(svd, sys.b, 6);
  r.centre_proximal_mm = x.head<3>();
  r.centre_distal_mm = x.tail<3>();
  double sum2 = 0.0;
  for (std::size_t i = 0; i < proximal.size(); ++i) {
    const double gap = (proximal[i].R * r.centre_proximal_mm + proximal[i].o_mm -
                        distal[i].R * r.centre_distal_mm - distal[i].o_mm)
                           .norm();
    sum2 += gap * gap;
    r.gap_max_mm = std::max(r.gap_max_mm, gap);
  }
  r.gap_rms_mm = std::sqrt(sum2 / static_cast<double>(proximal.size()));
  return r;
}

SaraResult solveSara(std::span<const PoseSample> proximal, std::span<const PoseSample> distal,
                     const FunctionalLimits& limits) {
  SaraResult r;
  r.motion_deg =
      checkTrial(proximal, distal, limits, "SARA", "flex and extend the joint about its hinge");
  r.frames = static_cast<int>(proximal.size());
  const System sys = buildSystem(proximal, distal);
  const Svd svd(sys.A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();  // descending
  // s5 measures the rotation about the hinge axis itself: without it the axis is undetermined.
  const double s5_ratio = s(0) > 0 ? s(4) / s(0) : 0.0;
  if (!(s5_ratio >= limits.min_sara_s5_ratio))
    throw CalibrationError(
        "functional trial: SARA axis not determined: s5/s1 = " + num("%.2g", s5_ratio) +
        " (limit " + num("%.2g", limits.min_sara_s5_ratio) +
        "); flex and extend the joint through a larger range");
  r.quality = s(5) / (s(3) + s(4));
  if (!(r.quality <= limits.max_sara_quality))
    throw CalibrationError(
        "functional trial: the trial is not a hinge movement: SARA quality "
        "s6/(s4+s5) = " +
        num("%.2f", r.quality) + " (limit " + num("%.2f", limits.max_sara_quality) +
        "); move the joint about its hinge axis only (flexion–extension)");
  const Eigen::Matrix<double, 6, 1> v = svd.matrixV().col(5);
  r.axis_proximal = v.head<3>().normalized();
  r.axis_distal = v.tail<3>().normalized();
  // Dropping s6 leaves the solution orthogonal to [a_p; a_d], which fixes one point on the axis
  // that is the same point in both frames.
  const Eigen::Matrix<double, 6, 1> x = truncatedSolve(svd, sys.b, 5);
  r.point_proximal_mm = x.head<3>();
  r.point_distal_mm = x.tail<3>();
  return r;
}

}  // namespace romscope
