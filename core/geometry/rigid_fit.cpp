#include "core/geometry/rigid_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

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
  const std::size_t n = a.size();
  double sw = 0, ma[3] = {0, 0, 0}, mb[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = weightAt(w, i);
    sw += wi;
    for (int k = 0; k < 3; ++k) {
      ma[k] += wi * a[i][k];
      mb[k] += wi * b[i][k];
    }
  }
  c.weight = sw;
  if (!(sw > 0)) return c;
  for (int k = 0; k < 3; ++k) {
    ma[k] /= sw;
    mb[k] /= sw;
  }
  double S[3][3] = {}, C[3][3] = {}, ea = 0, eb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = weightAt(w, i);
    const double pa[3] = {a[i][0] - ma[0], a[i][1] - ma[1], a[i][2] - ma[2]};
    const double pb[3] = {b[i][0] - mb[0], b[i][1] - mb[1], b[i][2] - mb[2]};
    for (int r = 0; r < 3; ++r) {
      const double wr = wi * pa[r];
      for (int k = 0; k < 3; ++k) {
        S[r][k] += wr * pb[k];
        C[r][k] += wr * pa[k];
      }
      ea += wr * pa[r];
      eb += wi * pb[r] * pb[r];
    }
  }
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      c.S(r, k) = S[r][k];
      c.C(r, k) = C[r][k];
    }
  c.model_centroid = {ma[0], ma[1], ma[2]};
  c.measured_centroid = {mb[0], mb[1], mb[2]};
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

// kOthers[k] = the three indices other than k, in order.
constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

double cofactor(const Eigen::Matrix4d& M, int row, int col) {
  const int* r = kOthers[row];
  const int* c = kOthers[col];
  const double d = det3(M(r[0], c[0]), M(r[0], c[1]), M(r[0], c[2]), M(r[1], c[0]), M(r[1], c[1]),
                        M(r[1], c[2]), M(r[2], c[0]), M(r[2], c[1]), M(r[2], c[2]));
  return ((row + col) & 1) == 0 ? d : -d;
}

// Null vector of a rank-3 symmetric 4×4 M: adj(M) = k·q·qᵀ, so the largest diagonal cofactor
// picks the best-conditioned adjugate column (7 3×3 determinants instead of 16).
Eigen::Vector4d adjugateNullVector(const Eigen::Matrix4d& M, double* norm) {
  int best = 0;
  double diag[4];
  for (int k = 0; k < 4; ++k) {
    diag[k] = cofactor(M, k, k);
    if (std::abs(diag[k]) > std::abs(diag[best])) best = k;
  }
  Eigen::Vector4d v;
  for (int k = 0; k < 4; ++k) v[k] = k == best ? diag[k] : cofactor(M, k, best);
  *norm = v.norm();
  return v;
}

// Largest and smallest root of the characteristic cubic of a PSD 3×3 matrix, by Newton from
// outside the root interval (monotone there, so no trigonometric closed form is needed).
void extremeEigenvalues(const Eigen::Matrix3d& C, double* lo, double* hi) {
  const double tr = C.trace();
  const double m = C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0) + C(0, 0) * C(2, 2) - C(0, 2) * C(2, 0) +
                   C(1, 1) * C(2, 2) - C(1, 2) * C(2, 1);
  const double det = C.determinant();
  const auto newton = [&](double x) {
    for (int it = 0; it < 60; ++it) {
      const double p = ((x - tr) * x + m) * x - det;
      const double dp = (3 * x - 2 * tr) * x + m;
      if (dp == 0) break;
      const double step = p / dp;
      x -= step;
      if (std::abs(step) <= 1e-12 * tr) break;
    }
    return x;
  };
  *hi = newton(tr);
  *lo = std::max(0.0, newton(0.0));
}

// sqrt(λmin/λmax) of the inertia tensor tr(C)·I − C, whose eigenvalues are tr − cᵢ.
double inertiaConditioning(const Eigen::Matrix3d& C) {
  double lo = 0, hi = 0;
  extremeEigenvalues(C, &lo, &hi);
  const double tr = C.trace();
  const double imin = tr - hi, imax = tr - lo;
  return imax > 0 ? std::sqrt(std::clamp(imin / imax, 0.0, 1.0)) : 0.0;
}

void finish(RigidFit& fit, std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
            std::span<const double> w, const Centred& c, bool conditioning) {
  fit.t = c.measured_centroid - fit.R * c.model_centroid;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += weightAt(w, i) * (fit.R * a[i] + fit.t - b[i]).squaredNorm();
  fit.rms_mm = std::sqrt(sum / c.weight);
  if (!conditioning) {
    fit.ill_conditioned = false;  // not computed: the caller knows the model's conditioning
    return;
  }
  fit.conditioning = inertiaConditioning(c.C);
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
                            std::span<const double> w, bool conditioning) {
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
  finish(fit, a, b, w, c, conditioning);
  return fit;
}

RigidFit fitRigid(std::span<const Eigen::Vector3d> model, std::span<const Eigen::Vector3d> measured,
                  std::span<const double> weights, const FitOptions& options) {
  if (options.solver == FitSolver::GaussNewton)
    return fitRigidGaussNewton(model, measured, weights, options);
  return fitRigidClosedForm(model, measured, weights, options.compute_conditioning);
}

double fitConditioning(std::span<const Eigen::Vector3d> points, std::span<const double> weights) {
  RigidFit fit;
  if (points.size() < 3) return 0.0;
  const Centred c = centre(points, points, weights);
  if (!(c.weight > 0)) return 0.0;
  fit.R.setIdentity();
  finish(fit, points, points, weights, c, true);
  return fit.conditioning;
}

}  // namespace romscope
