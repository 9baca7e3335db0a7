// The seed paper's solver: Gauss–Newton on rotation + translation, stopped on the 1-norm of the
// parameter step. Started from the triad of the first three non-collinear markers so that it
// converges to the global least-squares minimum like the closed form.
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"

namespace romscope {
namespace {

// Triad frame (columns X, Y, Z) of points p0, p1, p2; false when they are collinear.
bool triad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
           Eigen::Matrix3d* frame) {
  const Eigen::Vector3d x = p1 - p0;
  const Eigen::Vector3d n = x.cross(p2 - p0);
  if (x.norm() < 1e-9 || n.norm() < 1e-6 * x.norm() * (p2 - p0).norm()) return false;
  frame->col(0) = x.normalized();
  frame->col(2) = n.normalized();
  frame->col(1) = frame->col(2).cross(frame->col(0));
  return true;
}

Eigen::Matrix3d initialRotation(std::span<const Eigen::Vector3d> a,
                                std::span<const Eigen::Vector3d> b) {
  for (std::size_t k = 2; k < a.size(); ++k) {
    Eigen::Matrix3d fa, fb;
    if (triad(a[0], a[1], a[k], &fa) && triad(b[0], b[1], b[k], &fb)) return fb * fa.transpose();
  }
  return Eigen::Matrix3d::Identity();
}

}  // namespace

RigidFit fitRigidGaussNewton(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                             std::span<const double> w, const FitOptions& options) {
  // conditioning, validity and the residual come from the same code as the closed form
  RigidFit fit = fitRigidClosedForm(a, b, w, options.compute_conditioning);
  if (!fit.ok) return fit;
  const auto weight = [&](std::size_t i) { return w.empty() ? 1.0 : w[i]; };

  // Work on centred points (weighted centroids) so the translation unknown τ stays near 0 and
  // the step norm can fall to rounding level; t = b̄ + τ − R·ā afterwards.
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  double sw = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ca += weight(i) * a[i];
    cb += weight(i) * b[i];
    sw += weight(i);
  }
  ca /= sw;
  cb /= sw;
  Eigen::Matrix3d R = initialRotation(a, b);
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  // τ

  bool converged = false;
  int it = 0;
  for (; it < options.gn_max_iterations; ++it) {
    // r = R·a + t − b; left perturbation R ← exp([δ]×)·R gives ∂r/∂δ = −[R·a]×, ∂r/∂t = I.
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Eigen::Vector3d Ra = R * (a[i] - ca);
      const Eigen::Vector3d r = Ra + t - (b[i] - cb);
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>() = -skew(Ra);
      J.rightCols<3>().setIdentity();
      H.noalias() += weight(i) * J.transpose() * J;
      g.noalias() += weight(i) * J.transpose() * r;
    }
    const Eigen::Matrix<double, 6, 1> step = -H.ldlt().solve(g);
    if (!step.allFinite()) break;
    R = expSO3(step.head<3>()) * R;
    t += step.tail<3>();
    if (step.lpNorm<1>() < options.gn_step_tolerance) {
      converged = true;
      ++it;
      break;
    }
  }
  fit.R = projectToSO3(R);
  fit.iterations = it;
  fit.ok = converged;
  fit.t = cb + t - fit.R * ca;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += weight(i) * (fit.R * a[i] + fit.t - b[i]).squaredNorm();
  fit.rms_mm = std::sqrt(sum / sw);
  return fit;
}

}  // namespace romscope
