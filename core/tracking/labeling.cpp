#include "core/tracking/labeling.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/error/error.h"

// Scoring and decision rules (all distances in mm, scores in mm²):
//
//  - error(A)  = Σ over assigned definition pairs (i, j) of (|s_i − s_j| − D_ij)²; a pair is only
//    admissible when | |s_i − s_j| − D_ij | ≤ tol (checked on squared distances against the
//    precomputed window [(D − tol)², (D + tol)²], no sqrt in the test; the sqrt for the error is
//    taken only for pairs inside the window).
//  - cost(A)   = error(A) + penalty · missing(A), penalty = tol², so a complete assignment wins
//    over the same assignment with a marker dropped unless that marker's own pair errors add up
//    to more than tol² (a poorly fitting phantom in a missing marker's place is rejected).
//  - handedness: for a carrier with ≥ 4 markers, every quadruple whose four points all lie at
//    least max(1 mm, tol/2) from the plane of the other three is "robust"; the sign of its triple
//    product (m_b − m_a)·((m_c − m_a) × (m_d − m_a)) must be the definition's. The most robust
//    quadruple that is fully assigned decides; an assignment with no fully assigned robust
//    quadruple (e.g. 3 of 4 markers) is rejected when an unused stray would complete it into a
//    mirror image that fits (pair errors summing to less than the missing penalty) and none
//    completes it properly — otherwise dropping one marker of a mirrored carrier would be
//    accepted.
//  - ambiguity: with the chosen assignment A (error E1, missing penalties P1, pairs N1), the
//    carrier is ambiguous when some *distinct* assignment B (neither A nor B is the other with
//    markers dropped: B gives a stray a different marker or a marker a different stray, or
//    lacks a marker of A while having one A lacks) over all the frame's strays satisfies
//        cost(B) < P1 + (E1 + ε) / ambiguity_margin,   ε = N1 · (tol / 10)²,
//    i.e. its error is less than 1/margin times the best error (ratio rule of LabelingOptions),
//    each extra missing marker counted at its full penalty, and ε a noise floor so that two
//    assignments that both fit within noise count as ambiguous. margin ≤ 0 disables the flag.
//    A carrier labeled by continuity keeps the flag of the frame its identity came from.
//  - continuity: each marker seen in the previous frame takes the nearest untaken stray within
//    continuity_gate_mm of its previous position; with ≥ 3 found, every pairwise distance inside
//    its window and the handedness not mirrored, the carrier is accepted without the full search,
//    and markers not found that way are completed by the stray that fits the found ones best
//    (error below the missing-marker penalty, handedness kept). Otherwise: the full search.
//  - joint choice: each carrier's best assignment is searched independently; if two of them share
//    a stray, every order of the carriers is tried, each carrier taking its best assignment among
//    the strays its predecessors left, and the order with the lowest total cost (a carrier not
//    found costs 1e12) wins.
//  - more than kMaxStrays strays: only the first kMaxStrays are considered; the rest are ignored
//    and counted in LabelingResult::unassigned.

namespace romscope {
namespace {

using Mask = std::uint64_t;
static_assert(kMaxStrays <= 64, "stray sets are 64-bit masks");
static_assert(kMaxCarrierMarkers <= 8, "quadruple table sized for C(8,4)");

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNotFoundCost = 1e12;

constexpr Mask bit(int s) {
  return Mask{1} << s;
}

Mask firstN(int n) {
  return n >= 64 ? ~Mask{0} : bit(n) - 1;
}

bool inWindow(double d2, double low2, double high2) {
  return d2 >= low2 && d2 <= high2;
}  // NaN fails

// Every marker assigned in `a` has the same stray in `b` (b is a with markers added).
bool subAssignment(const std::array<int, kMaxCarrierMarkers>& a,
                   const std::array<int, kMaxCarrierMarkers>& b, int n) {
  for (int i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (a[si] >= 0 && a[si] != b[si]) return false;
  }
  return true;
}

// B distinct from A: neither is the other with markers dropped, i.e. some stray is given to a
// different marker, some marker to a different stray, or each has a marker the other lacks.
bool distinct(const std::array<int, kMaxCarrierMarkers>& a,
              const std::array<int, kMaxCarrierMarkers>& b, int n) {
  return !subAssignment(a, b, n) && !subAssignment(b, a, n);
}

double tripleProduct(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a));
}

}  // namespace

struct StrayLabeler::Search {
  int carrier = 0;
  int n = 0;
  int max_missing = 0;
  int stray_count = 0;
  Mask allowed = 0;
  double bound = kInf;
  const Assignment* distinct_from = nullptr;
  std::span<const Eigen::Vector3d> strays;
  bool stop = false;
  std::array<int, kMaxCarrierMarkers> stray{};
  Assignment best{};
};

StrayLabeler::StrayLabeler(std::vector<CarrierDefinition> carriers, LabelingOptions options)
    : carriers_(std::move(carriers)), options_(options) {
  if (carriers_.size() > static_cast<std::size_t>(kMaxCarriers))
    throw Error(ErrorKind::Input, "the labeler",
                std::to_string(carriers_.size()) + " carriers; at most " +
                    std::to_string(kMaxCarriers) + " are supported");
  const double tol = std::max(options_.distance_tolerance_mm, 0.0);
  penalty_ = std::max(tol * tol, 1e-6);
  const double robust_height = std::max(1.0, 0.5 * tol);
  for (std::size_t c = 0; c < carriers_.size(); ++c) {
    const auto& m = carriers_[c].markers_mm;
    requireTrackableCarrier(carriers_[c], "the labeler");
    const int n = static_cast<int>(m.size());
    count_[c] = n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
        const double d = (m[si] - m[sj]).norm();
        distance_[c][si][sj] = d;
        const double lo = std::max(d - tol, 0.0), hi = d + tol;
        low2_[c][si][sj] = lo * lo;
        high2_[c][si][sj] = hi * hi;
      }
    // robust quadruples for the handedness test
    std::array<double, 70> quality{};
    int q = 0;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int cc = b + 1; cc < n; ++cc)
          for (int d = cc + 1; d < n; ++d) {
            const auto &pa = m[static_cast<std::size_t>(a)], &pb = m[static_cast<std::size_t>(b)],
                       &pc = m[static_cast<std::size_t>(cc)], &pd = m[static_cast<std::size_t>(d)];
            const double v = tripleProduct(pa, pb, pc, pd);
            const double face =
                std::max({(pb - pa).cross(pc - pa).norm(), (pb - pa).cross(pd - pa).norm(),
                          (pc - pa).cross(pd - pa).norm(), (pc - pb).cross(pd - pb).norm()});
            if (face <= 0) continue;
            const double min_height = std::abs(v) / face;  // nearest point-to-opposite-face
            if (min_height < robust_height) continue;
            Quad quad;
            quad.m = {static_cast<std::int8_t>(a), static_cast<std::int8_t>(b),
                      static_cast<std::int8_t>(cc), static_cast<std::int8_t>(d)};
            quad.sign = v > 0 ? 1 : -1;
            // insertion by quality, most robust first
            int k = q++;
            while (k > 0 && quality[static_cast<std::size_t>(k - 1)] < min_height) {
              quality[static_cast<std::size_t>(k)] = quality[static_cast<std::size_t>(k - 1)];
              quads_[c][static_cast<std::size_t>(k)] = quads_[c][static_cast<std::size_t>(k - 1)];
              --k;
            }
            quality[static_cast<std::size_t>(k)] = min_height;
            quads_[c][static_cast<std::size_t>(k)] = quad;
          }
    quad_count_[c] = q;
  }
}

void StrayLabeler::reset() {
  has_previous_.fill(false);
  previous_ambiguous_.fill(false);
}

void StrayLabeler::computeDistances(std::span<const Eigen::Vector3d> strays) {
  const int n = static_cast<int>(strays.size());
  for (int s = 0; s < n; ++s) {
    const auto ss = static_cast<std::size_t>(s);
    stray_d2_[ss][ss] = 0;
    for (int t = s + 1; t < n; ++t) {
      const auto st = static_cast<std::size_t>(t);
      stray_d2_[ss][st] = stray_d2_[st][ss] = (strays[ss] - strays[st]).squaredNorm();
    }
  }
}

// +1: the most robust fully assigned quadruple has the definition's handedness; −1: mirrored;
// 0: no robust quadruple is fully assigned (planar carrier, or too few markers).
int StrayLabeler::handedness(int carrier, const std::array<int, kMaxCarrierMarkers>& stray,
                             std::span<const Eigen::Vector3d> strays) const {
  const auto c = static_cast<std::size_t>(carrier);
  for (int k = 0; k < quad_count_[c]; ++k) {
    const Quad& q = quads_[c][static_cast<std::size_t>(k)];
    const int a = stray[static_cast<std::size_t>(q.m[0])],
              b = stray[static_cast<std::size_t>(q.m[1])],
              cc = stray[static_cast<std::size_t>(q.m[2])],
              d = stray[static_cast<std::size_t>(q.m[3])];
    if (a < 0 || b < 0 || cc < 0 || d < 0) continue;
    const double v =
        tripleProduct(strays[static_cast<std::size_t>(a)], strays[static_cast<std::size_t>(b)],
                      strays[static_cast<std::size_t>(cc)], strays[static_cast<std::size_t>(d)]);
    return (v > 0 ? 1 : -1) == q.sign ? 1 : -1;
  }
  return 0;
}

void StrayLabeler::leaf(Search& s, Mask used, int missing, double error, int pairs) const {
  const auto c = static_cast<std::size_t>(s.carrier);
  const double cost = error + penalty_ * missing;
  if (cost >= s.bound) return;
  if (s.distinct_from != nullptr && !distinct(s.stray, s.distinct_from->stray, s.n)) return;
  const int hand = handedness(s.carrier, s.stray, s.strays);
  if (hand < 0) return;
  if (hand == 0 && missing > 0 && quad_count_[c] > 0) {
    // undetermined handedness: would an unused stray complete this into a mirror image?
    bool mirrored = false, proper = false;
    for (int m = 0; m < s.n && !proper; ++m) {
      const auto sm = static_cast<std::size_t>(m);
      if (s.stray[sm] >= 0) continue;
      Mask avail = s.allowed & ~used;
      while (avail != 0 && !proper) {
        const int t = std::countr_zero(avail);
        avail &= avail - 1;
        bool fits = true;
        double e = 0;
        for (int j = 0; j < s.n && fits; ++j) {
          const int u = s.stray[static_cast<std::size_t>(j)];
          if (u < 0) continue;
          const auto sj = static_cast<std::size_t>(j);
          const double d2 = stray_d2_[static_cast<std::size_t>(t)][static_cast<std::size_t>(u)];
          fits = inWindow(d2, low2_[c][sm][sj], high2_[c][sm][sj]);
          const double r = std::sqrt(d2) - distance_[c][sm][sj];
          e += r * r;
        }
        // only a completion that would be accepted (error below the missing penalty) counts
        if (!fits || e >= penalty_) continue;
        auto trial = s.stray;
        trial[sm] = t;
        const int h = handedness(s.carrier, trial, s.strays);
        mirrored = mirrored || h < 0;
        proper = proper || h > 0;
      }
    }
    if (mirrored && !proper) return;
  }
  s.best.stray = s.stray;
  s.best.error = error;
  s.best.cost = cost;
  s.best.pairs = pairs;
  s.best.visible = s.n - missing;
  s.best.used = used;
  s.best.found = true;
  s.bound = cost;
  if (s.distinct_from != nullptr) s.stop = true;  // existence is all the ambiguity test needs
}

void StrayLabeler::descend(Search& s, int marker, Mask used, int missing, double error,
                           int pairs) const {
  if (marker == s.n) {
    leaf(s, used, missing, error, pairs);
    return;
  }
  const auto c = static_cast<std::size_t>(s.carrier);
  const auto i = static_cast<std::size_t>(marker);
  const auto& low = low2_[c][i];
  const auto& high = high2_[c][i];
  const auto& def = distance_[c][i];
  const double base = error + penalty_ * missing;
  Mask avail = s.allowed & ~used;
  // pre-filter against the first assigned marker: one branchless pass over its distance row
  int first = 0;
  while (first < marker && s.stray[static_cast<std::size_t>(first)] < 0) ++first;
  if (first < marker) {
    const auto sf = static_cast<std::size_t>(first);
    const auto& row = stray_d2_[static_cast<std::size_t>(s.stray[sf])];
    const double lo = low[sf], hi = high[sf];
    Mask fits = 0;
    for (int t = 0; t < s.stray_count; ++t)
      fits |= static_cast<Mask>(inWindow(row[static_cast<std::size_t>(t)], lo, hi)) << t;
    avail &= fits;
  }
  while (avail != 0) {
    const int t = std::countr_zero(avail);
    avail &= avail - 1;
    const auto& d2row = stray_d2_[static_cast<std::size_t>(t)];
    double e = 0;
    int p = 0;
    bool ok = true;
    for (int j = first; j < marker; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      const int u = s.stray[sj];
      if (u < 0) continue;
      const double d2 = d2row[static_cast<std::size_t>(u)];
      if (j != first && !inWindow(d2, low[sj], high[sj])) {
        ok = false;
        break;
      }
      const double r = std::sqrt(d2) - def[sj];  // only for pairs inside the window
      e += r * r;
      ++p;
    }
    if (!ok || base + e >= s.bound) continue;
    s.stray[i] = t;
    descend(s, marker + 1, used | bit(t), missing, error + e, pairs + p);
    if (s.stop) return;
  }
  s.stray[i] = -1;
  if (missing < s.max_missing && base + penalty_ < s.bound)
    descend(s, marker + 1, used, missing + 1, error, pairs);
}

StrayLabeler::Assignment StrayLabeler::search(int carrier, std::span<const Eigen::Vector3d> strays,
                                              Mask allowed, double bound,
                                              const Assignment* distinct_from) const {
  Search s;
  s.carrier = carrier;
  s.n = count_[static_cast<std::size_t>(carrier)];
  s.stray_count = static_cast<int>(strays.size());
  s.allowed = allowed & firstN(s.stray_count);
  s.bound = bound;
  s.distinct_from = distinct_from;
  s.strays = strays;
  s.stray.fill(-1);
  s.best.stray.fill(-1);
  if (std::popcount(s.allowed) < 3) return s.best;
  // Raise the missing-marker budget step by step: an assignment with k markers missing costs at
  // least k·penalty, so once something cheaper is found the larger budgets are not searched (the
  // complete assignment found first prunes nearly every "missing" branch).
  for (int k = 0; k <= s.n - 3 && !s.stop; ++k) {
    if (penalty_ * k >= s.bound) break;
    s.max_missing = k;
    descend(s, 0, 0, 0, 0.0, 0);
  }
  return s.best;
}

bool StrayLabeler::continuity(int carrier, std::span<const Eigen::Vector3d> strays, Mask taken,
                              Assignment& out) const {
  const auto c = static_cast<std::size_t>(carrier);
  const int n = count_[c];
  const int stray_count = static_cast<int>(strays.size());
  const double gate2 = options_.continuity_gate_mm * options_.continuity_gate_mm;
  Assignment a;
  a.stray.fill(-1);
  Mask used = 0;
  int visible = 0;
  for (int i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (!previous_seen_[c][si]) continue;
    int nearest = -1;
    double nearest2 = gate2;
    for (int t = 0; t < stray_count; ++t) {
      if (((taken | used) & bit(t)) != 0) continue;
      const double d2 = (strays[static_cast<std::size_t>(t)] - previous_[c][si]).squaredNorm();
      if (d2 <= nearest2) {
        nearest2 = d2;
        nearest = t;
      }
    }
    if (nearest < 0) continue;
    a.stray[si] = nearest;
    used |= bit(nearest);
    ++visible;
  }
  if (visible < 3) return false;
  double error = 0;
  int pairs = 0;
  for (int i = 0; i < n; ++i) {
    const int si = a.stray[static_cast<std::size_t>(i)];
    if (si < 0) continue;
    for (int j = 0; j < i; ++j) {
      const int sj = a.stray[static_cast<std::size_t>(j)];
      if (sj < 0) continue;
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      const double d2 =
          (strays[static_cast<std::size_t>(si)] - strays[static_cast<std::size_t>(sj)])
              .squaredNorm();
      if (!inWindow(d2, low2_[c][ui][uj], high2_[c][ui][uj])) return false;
      const double r = std::sqrt(d2) - distance_[c][ui][uj];
      error += r * r;
      ++pairs;
    }
  }
  if (handedness(carrier, a.stray, strays) < 0) return false;
  // markers not seen last frame (or lost now): the stray that fits the found markers best, if its
  // error is below the missing-marker penalty and it keeps the handedness
  for (int m = 0; m < n; ++m) {
    const auto sm = static_cast<std::size_t>(m);
    if (a.stray[sm] >= 0) continue;
    int pick = -1;
    double pick_error = penalty_;
    int pick_pairs = 0;
    for (int t = 0; t < stray_count; ++t) {
      if (((taken | used) & bit(t)) != 0) continue;
      double e = 0;
      int p = 0;
      bool fits = true;
      for (int j = 0; j < n && fits; ++j) {
        const int u = a.stray[static_cast<std::size_t>(j)];
        if (u < 0) continue;
        const auto sj = static_cast<std::size_t>(j);
        const double d2 =
            (strays[static_cast<std::size_t>(t)] - strays[static_cast<std::size_t>(u)])
                .squaredNorm();
        fits = inWindow(d2, low2_[c][sm][sj], high2_[c][sm][sj]);
        const double r = std::sqrt(d2) - distance_[c][sm][sj];
        e += r * r;
        ++p;
      }
      if (!fits || e >= pick_error) continue;
      auto trial = a.stray;
      trial[sm] = t;
      if (handedness(carrier, trial, strays) < 0) continue;
      pick = t;
      pick_error = e;
      pick_pairs = p;
    }
    if (pick < 0) continue;
    a.stray[sm] = pick;
    used |= bit(pick);
    ++visible;
    error += pick_error;
    pairs += pick_pairs;
  }
  a.error = error;
  a.cost = error + penalty_ * (n - visible);
  a.pairs = pairs;
  a.visible = visible;
  a.used = used;
  a.found = true;
  out = a;
  return true;
}

void StrayLabeler::resolveConflicts(std::span<const int> pending,
                                    std::span<const Eigen::Vector3d> strays, Mask allowed,
                                    std::array<Assignment, kMaxCarriers>& chosen) const {
  std::array<int, kMaxCarriers> order{};
  const int np = static_cast<int>(pending.size());
  std::copy(pending.begin(), pending.end(), order.begin());
  // pending is in ascending order already: the first permutation of next_permutation
  double best_total = kInf;
  std::array<Assignment, kMaxCarriers> best = chosen;
  do {
    std::array<Assignment, kMaxCarriers> trial = chosen;
    Mask left = allowed;
    double total = 0;
    for (int k = 0; k < np && total < best_total; ++k) {
      const int c = order[static_cast<std::size_t>(k)];
      Assignment a = search(c, strays, left, kInf, nullptr);
      total += a.found ? a.cost : kNotFoundCost;
      left &= ~a.used;
      trial[static_cast<std::size_t>(c)] = a;
    }
    if (total < best_total) {
      best_total = total;
      best = trial;
    }
  } while (std::next_permutation(order.begin(), order.begin() + np));
  chosen = best;
}

LabelingResult StrayLabeler::label(std::span<const Eigen::Vector3d> strays_in) {
  const int ncar = static_cast<int>(carriers_.size());
  // extras beyond kMaxStrays are ignored (and counted as unassigned)
  const auto strays = strays_in.first(std::min<std::size_t>(strays_in.size(), kMaxStrays));
  const Mask all = firstN(static_cast<int>(strays.size()));
  LabelingResult result;
  result.carrier_count = ncar;

  std::array<Assignment, kMaxCarriers> chosen{};
  std::array<bool, kMaxCarriers> by_continuity{};
  std::array<bool, kMaxCarriers> ambiguous{};
  Mask taken = 0;
  if (options_.use_continuity) {
    for (int c = 0; c < ncar; ++c) {
      const auto sc = static_cast<std::size_t>(c);
      if (!has_previous_[sc] || !continuity(c, strays, taken, chosen[sc])) continue;
      by_continuity[sc] = true;
      ambiguous[sc] = previous_ambiguous_[sc];
      taken |= chosen[sc].used;
    }
  }

  std::array<int, kMaxCarriers> pending{};
  int np = 0;
  for (int c = 0; c < ncar; ++c)
    if (!by_continuity[static_cast<std::size_t>(c)]) pending[static_cast<std::size_t>(np++)] = c;
  if (np > 0) {
    computeDistances(strays);
    Mask seen = 0;
    bool conflict = false;
    for (int k = 0; k < np; ++k) {
      const auto sc = static_cast<std::size_t>(pending[static_cast<std::size_t>(k)]);
      chosen[sc] = search(static_cast<int>(sc), strays, all & ~taken, kInf, nullptr);
      conflict = conflict || (seen & chosen[sc].used) != 0;
      seen |= chosen[sc].used;
    }
    if (conflict)
      resolveConflicts(std::span<const int>(pending.data(), static_cast<std::size_t>(np)), strays,
                       all & ~taken, chosen);
    if (options_.ambiguity_margin > 0) {
      const double floor2 = 0.01 * options_.distance_tolerance_mm * options_.distance_tolerance_mm;
      for (int k = 0; k < np; ++k) {
        const auto sc = static_cast<std::size_t>(pending[static_cast<std::size_t>(k)]);
        const Assignment& a = chosen[sc];
        if (!a.found) continue;
        const double penalties = a.cost - a.error;
        const double threshold =
            penalties + (a.error + floor2 * a.pairs) / options_.ambiguity_margin;
        ambiguous[sc] = search(static_cast<int>(sc), strays, all, threshold, &a).found;
      }
    }
  }

  Mask assigned = 0;
  for (int c = 0; c < ncar; ++c) {
    const auto sc = static_cast<std::size_t>(c);
    const Assignment& a = chosen[sc];
    CarrierLabel& l = result.carriers[sc];
    l.count = count_[sc];
    l.stray.fill(-1);
    if (a.found) {
      l.stray = a.stray;
      l.visible = a.visible;
      l.valid = a.visible >= 3;
      l.ambiguous = ambiguous[sc];
      l.from_continuity = by_continuity[sc];
      l.distance_rms_mm = a.pairs > 0 ? std::sqrt(a.error / a.pairs) : 0.0;
      assigned |= a.used;
    }
    // previous frame for continuity; a carrier not found forgets its previous state
    has_previous_[sc] = l.valid;
    previous_ambiguous_[sc] = l.valid && l.ambiguous;
    for (int i = 0; i < l.count; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const int s = l.stray[si];
      previous_seen_[sc][si] = l.valid && s >= 0;
      if (previous_seen_[sc][si]) previous_[sc][si] = strays[static_cast<std::size_t>(s)];
    }
  }
  result.unassigned = static_cast<int>(strays_in.size()) - std::popcount(assigned);
  return result;
}

CarrierObservation StrayLabeler::observation(const LabelingResult& result, int carrier,
                                             std::span<const Eigen::Vector3d> strays) const {
  CarrierObservation obs;
  if (carrier < 0 || carrier >= result.carrier_count || carrier >= kMaxCarriers) return obs;
  const CarrierLabel& l = result.carriers[static_cast<std::size_t>(carrier)];
  obs.count = std::clamp(l.count, 0, kMaxCarrierMarkers);
  for (int i = 0; i < obs.count; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const int s = l.stray[si];
    if (s < 0 || static_cast<std::size_t>(s) >= strays.size()) continue;
    obs.position_mm[si] = strays[static_cast<std::size_t>(s)];
    obs.visible[si] = true;
  }
  return obs;
}

}  // namespace romscope
