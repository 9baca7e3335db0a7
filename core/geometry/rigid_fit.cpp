#include "core/geometry/rigid_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace romscope {
namespace {

struct Centred {
  Eigen::Vector3d model_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // Σ w·a·bᵀ of the centred points
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();  // Σ w·a·aᵀ (model scatter)
  double energy = 0;                            // (Σ w|a|² + Σ w|b|²) / 2
  double weight = 0;
};

double weightAt(std::span<const double> weights, std::size_t i) {
  return weights.empty() ? 1.0 : weights[i];
}

Centred centre(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
               std::span<const double> w) {
  Centred c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double wi = weightAt(w, i);
    c.weight += wi;
    c.model_centroid += wi * a[i];
    c.measured_centroid += wi * b[i];
  }
  if (!(c.weight > 0)) return c;
  c.model_centroid /= c.weight;
  c.measured_centroid /= c.weight;
  double ea = 0, eb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double wi = weightAt(w, i);
    const Eigen::Vector3d ca = a[i] - c.model_centroid;
    const Eigen::Vector3d cb = b[i] - c.measured_centroid;
    c.S.noalias() += wi * ca * cb.transpose();
    c.C.noalias() += wi * ca * ca.transpose();
    ea += wi * ca.squaredNorm();
    eb += wi * cb.squaredNorm();
  }
  c.energy = 0.5 * (ea + eb);
  return c;
}

// Horn's symmetric 4×4 matrix: its top eigenvector is the quaternion taking model to measured.
Eigen::Matrix4d hornMatrix(const Eigen::Matrix3d& S) {
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2);
  const double yx = S(1, 0), yy = S(1, 1), yz = S(1, 2);
  const double zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,  //
      yz - zy, xx - yy - zz, xy + yx, zx + xz,   //
      zx - xz, xy + yx, -xx + yy - zz, yz + zy,  //
      xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  return N;
}

double det3(double a, double b, double c, double d, double e, double f, double g, double h,
            double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

// Null vector of a rank-3 symmetric 4×4 M from the largest of its adjugate columns.
Eigen::Vector4d adjugateNullVector(const Eigen::Matrix4d& M, double* best_norm) {
  Eigen::Vector4d best = Eigen::Vector4d::Zero();
  *best_norm = 0;
  for (int skip = 0; skip < 4; ++skip) {
    int r[3], n = 0;
    for (int k = 0; k < 4; ++k)
      if (k != skip) r[n++] = k;
    Eigen::Vector4d v;
    for (int col = 0; col < 4; ++col) {
      int c[3], m = 0;
      for (int k = 0; k < 4; ++k)
        if (k != col) c[m++] = k;
      const double d = det3(M(r[0], c[0]), M(r[0], c[1]), M(r[0], c[2]), M(r[1], c[0]),
                            M(r[1], c[1]), M(r[1], c[2]), M(r[2], c[0]), M(r[2], c[1]),
                            M(r[2], c[2]));
      v[col] = (col % 2 == 0) ? d : -d;
    }
    const double norm = v.squaredNorm();
    if (norm > *best_norm) {
      *best_norm = norm;
      best = v;
    }
  }
  *best_norm = std::sqrt(*best_norm);
  return best;
}

void finish(RigidFit& fit, std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
            std::span<const double> w, const Centred& c) {
  fit.t = c.measured_centroid - fit.R * c.model_centroid;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += weightAt(w, i) * (fit.R * a[i] + fit.t - b[i]).squaredNorm();
  fit.rms_mm = std::sqrt(sum / c.weight);
  // Inertia tensor I = tr(C)·I − C has eigenvalues tr − cᵢ.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(c.C, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  const double tr = ev.sum();
  const double imax = tr - ev[0];
  const double imin = tr - ev[2];
  fit.conditioning = imax > 0 ? std::sqrt(std::max(0.0, imin) / imax) : 0.0;
  fit.ill_conditioned = fit.conditioning < kIllConditionedBelow;
}

bool validInput(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                std::span<const double> w) {
  if (a.size() < 3 || a.size() != b.size()) return false;
  if (!w.empty() && w.size() != a.size()) return false;
  for (double wi : w)
    if (!(wi >= 0) || !std::isfinite(wi)) return false;
  return true;
}

}  // namespace

RigidFit fitRigidClosedForm(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                            std::span<const double> w) {
  RigidFit fit;
  if (!validInput(a, b, w)) return fit;
  const Centred c = centre(a, b, w);
  if (!(c.weight > 0) || !(c.energy > 0)) return fit;

  const Eigen::Matrix4d N = hornMatrix(c.S);
  // det(N − λI) = λ⁴ + c2·λ² + c1·λ + c0 (N is traceless); the top root is ≤ the mean energy.
  const double c2 = -2.0 * c.S.squaredNorm();
  const double c1 = -8.0 * c.S.determinant();
  const double c0 = N.determinant();
  double lambda = c.energy;
  int iterations = 0;
  for (; iterations < 50; ++iterations) {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    const double dp = 4.0 * l2 * lambda + 2.0 * c2 * lambda + c1;
    if (dp == 0) break;
    const double step = p / dp;
    lambda -= step;
    if (std::abs(step) <= 1e-13 * std::abs(lambda)) break;
  }
  fit.iterations = iterations + 1;

  double norm = 0;
  Eigen::Vector4d q = adjugateNullVector(N - lambda * Eigen::Matrix4d::Identity(), &norm);
  const double scale = std::abs(lambda);
  if (!(norm > 1e-4 * scale * scale * scale) || !q.allFinite()) {
    // top eigenvalue (nearly) repeated: collinear points or a 180° ambiguity
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
    q = eig.eigenvectors().col(3);
  }
  q.normalize();
  fit.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  fit.ok = true;
  finish(fit, a, b, w, c);
  return fit;
}

RigidFit fitRigid(std::span<const Eigen::Vector3d> model, std::span<const Eigen::Vector3d> measured,
                  std::span<const double> weights, const FitOptions& options) {
  if (options.solver == FitSolver::GaussNewton)
    return fitRigidGaussNewton(model, measured, weights, options);
  return fitRigidClosedForm(model, measured, weights);
}

double fitConditioning(std::span<const Eigen::Vector3d> points, std::span<const double> weights) {
  RigidFit fit;
  if (points.size() < 3) return 0.0;
  const Centred c = centre(points, points, weights);
  if (!(c.weight > 0)) return 0.0;
  fit.R.setIdentity();
  finish(fit, points, points, weights, c);
  return fit.conditioning;
}

}  // namespace romscope
