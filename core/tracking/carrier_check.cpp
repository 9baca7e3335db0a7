// checkCarrierDefinition: warnings for carrier definitions that cannot be labeled reliably.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/tracking/labeling.h"

namespace romscope {
namespace {

constexpr double kMinMarkerSpacingMm = 10.0;

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string pairName(int a, int b) {
  return std::to_string(a + 1) + "–" + std::to_string(b + 1);
}

std::string markerList(const std::vector<int>& markers) {
  std::string s;
  for (std::size_t k = 0; k < markers.size(); ++k) {
    if (k > 0) s += k + 1 == markers.size() ? " and " : ", ";
    s += std::to_string(markers[k] + 1);
  }
  return s;
}

// Enumerates the permutations σ with |D(i,j) − D(σi,σj)| ≤ tol for all pairs (backtracking).
struct SymmetrySearch {
  int n = 0;
  double tol = 0;
  const std::vector<std::vector<double>>* d = nullptr;
  std::array<int, kMaxCarrierMarkers> perm{};
  int nontrivial = 0;
  std::array<int, kMaxCarrierMarkers> example{};
  std::vector<bool> moved;
  // handedness: for a non-coplanar layout, whether each symmetry keeps or flips a reference
  // quadruple's triple-product sign
  std::array<int, 4> quad{};
  bool chiral = false;
  double quad_sign = 0;
  const std::vector<Eigen::Vector3d>* m = nullptr;
  int proper = 0;
  int mirror = 0;

  void run(int i, unsigned used) {
    if (i == n) {
      bool identity = true;
      for (int k = 0; k < n; ++k) identity = identity && perm[static_cast<std::size_t>(k)] == k;
      if (identity) return;
      if (nontrivial++ == 0) example = perm;
      for (int k = 0; k < n; ++k)
        if (perm[static_cast<std::size_t>(k)] != k) moved[static_cast<std::size_t>(k)] = true;
      if (chiral) {
        const auto& p = *m;
        auto at = [&](int k) -> const Eigen::Vector3d& {
          return p[static_cast<std::size_t>(
              perm[static_cast<std::size_t>(quad[static_cast<std::size_t>(k)])])];
        };
        const double v = (at(1) - at(0)).dot((at(2) - at(0)).cross(at(3) - at(0)));
        (v * quad_sign > 0 ? proper : mirror) += 1;
      } else {
        ++proper;
      }
      return;
    }
    for (int t = 0; t < n; ++t) {
      if ((used >> t) & 1u) continue;
      bool ok = true;
      for (int j = 0; j < i && ok; ++j)
        ok = std::abs((*d)[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] -
                      (*d)[static_cast<std::size_t>(t)]
                          [static_cast<std::size_t>(perm[static_cast<std::size_t>(j)])]) <= tol;
      if (!ok) continue;
      perm[static_cast<std::size_t>(i)] = t;
      run(i + 1, used | (1u << t));
    }
  }
};

// Pairs of markers whose distances differ by less than 2×tolerance: the labeler can confuse them.
void warnNearEqualDistances(const std::string& who, const std::vector<std::vector<double>>& d,
                            double tol, std::vector<std::string>& warnings) {
  const int n = static_cast<int>(d.size());
  struct Pair {
    int a, b;
    double d;
  };
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      pairs.push_back({i, j, d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]});
  for (std::size_t p = 0; p < pairs.size(); ++p)
    for (std::size_t q = p + 1; q < pairs.size(); ++q) {
      const Pair &x = pairs[p], &y = pairs[q];
      if (std::abs(x.d - y.d) >= 2 * tol) continue;
      std::string what;
      // shared marker: the two others can be confused; otherwise the two pairs
      int shared = -1, ox = -1, oy = -1;
      if (x.a == y.a)
        shared = x.a, ox = x.b, oy = y.b;
      else if (x.a == y.b)
        shared = x.a, ox = x.b, oy = y.a;
      else if (x.b == y.a)
        shared = x.b, ox = x.a, oy = y.b;
      else if (x.b == y.b)
        shared = x.b, ox = x.a, oy = y.a;
      if (shared >= 0)
        what = "markers " + std::to_string(std::min(ox, oy) + 1) + " and " +
               std::to_string(std::max(ox, oy) + 1) + " can be confused";
      else
        what = "pairs " + pairName(x.a, x.b) + " and " + pairName(y.a, y.b) + " can be confused";
      warnings.push_back(who + "distances " + pairName(x.a, x.b) + " (" + mm(x.d) + " mm) and " +
                         pairName(y.a, y.b) + " (" + mm(y.d) +
                         " mm) differ by less than 2×tolerance; " + what);
    }
}

// A nontrivial relabeling that keeps every distance within tolerance: a symmetric layout.
void warnSymmetry(const std::string& who, const std::vector<Eigen::Vector3d>& m,
                  const std::vector<std::vector<double>>& d, double tol,
                  std::vector<std::string>& warnings) {
  const int n = static_cast<int>(m.size());
  SymmetrySearch s;
  s.n = n;
  s.tol = tol;
  s.d = &d;
  s.m = &m;
  s.moved.assign(static_cast<std::size_t>(n), false);
  // most non-coplanar quadruple (largest |volume| over its largest face) for handedness
  double best = 0;
  const double robust_height = std::max(1.0, 0.5 * tol);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        for (int e = c + 1; e < n; ++e) {
          const auto &pa = m[static_cast<std::size_t>(a)], &pb = m[static_cast<std::size_t>(b)],
                     &pc = m[static_cast<std::size_t>(c)], &pe = m[static_cast<std::size_t>(e)];
          const double v = (pb - pa).dot((pc - pa).cross(pe - pa));
          const double face =
              std::max({(pb - pa).cross(pc - pa).norm(), (pb - pa).cross(pe - pa).norm(),
                        (pc - pa).cross(pe - pa).norm(), (pc - pb).cross(pe - pb).norm()});
          if (face <= 0) continue;
          const double h = std::abs(v) / face;
          if (h >= robust_height && h > best) {
            best = h;
            s.quad = {a, b, c, e};
            s.quad_sign = v;
            s.chiral = true;
          }
        }
  s.run(0, 0u);
  if (s.nontrivial > 0) {
    std::string example;
    for (int k = 0; k < n; ++k) {
      const int to = s.example[static_cast<std::size_t>(k)];
      if (to == k) continue;
      if (!example.empty()) example += ", ";
      example += std::to_string(k + 1) + "→" + std::to_string(to + 1);
    }
    std::vector<int> moved;
    for (int k = 0; k < n; ++k)
      if (s.moved[static_cast<std::size_t>(k)]) moved.push_back(k);
    std::string kind;
    if (s.chiral && s.proper == 0)
      kind = "mirror symmetry; only the handedness check tells the labelings apart";
    else if (s.chiral && s.mirror > 0)
      kind = "rotational and mirror symmetry";
    else
      kind = "symmetric layout";
    warnings.push_back(
        who + "relabeling " + example + " preserves every pairwise distance within tolerance (" +
        kind + ", " + std::to_string(s.nontrivial) + " such relabeling" +
        (s.nontrivial > 1 ? "s" : "") + "); markers " + markerList(moved) + " can be confused");
  }
}

}  // namespace

std::vector<std::string> checkCarrierDefinition(const CarrierDefinition& carrier,
                                                double distance_tolerance_mm) {
  std::vector<std::string> warnings;
  const std::string who = "carrier \"" + carrier.name + "\": ";
  const auto& m = carrier.markers_mm;
  const int n = static_cast<int>(m.size());
  const double tol = std::max(distance_tolerance_mm, 0.0);
  if (const auto problem = carrierDefinitionProblem(carrier)) {
    warnings.push_back("carrier \"" + carrier.name + "\" " + *problem);
    return warnings;
  }

  std::vector<std::vector<double>> d(static_cast<std::size_t>(n),
                                     std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          (m[static_cast<std::size_t>(i)] - m[static_cast<std::size_t>(j)]).norm();

  // markers too close together
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dij = d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      if (dij < kMinMarkerSpacingMm)
        warnings.push_back(who + "markers " + std::to_string(i + 1) + " and " +
                           std::to_string(j + 1) + " are " + mm(dij) +
                           " mm apart (closer than 10 mm); the tracker may merge or swap them");
    }

  warnNearEqualDistances(who, d, tol, warnings);
  warnSymmetry(who, m, d, tol, warnings);
  return warnings;
}

}  // namespace romscope
