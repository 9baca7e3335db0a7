#pragma once
// Labeling of unlabeled stray markers to carriers by matching inter-marker distances.
//
// Per frame: first try continuity (each carrier marker's nearest stray to its position in the
// previous frame, accepted when every pairwise distance still matches the definition); else a
// full search over assignments of strays to definition markers, pruned by pairwise distance
// tolerance, allowing markers to be missing as long as 3 remain; phantom (extra) strays are left
// unassigned. Mirror images are rejected (a proper rotation must map definition to strays).
// Carriers are assigned jointly so that no stray serves two carriers. A carrier whose best and
// second-best assignments score within the ambiguity margin is flagged ambiguous.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/tracking/carrier.h"

namespace romscope {

struct LabelingOptions {
  double distance_tolerance_mm = 2.0;  // a pairwise distance may differ this much (≈10σ at 0.25 mm)
  double continuity_gate_mm = 20.0;  // max marker travel between frames for the continuity path
  double ambiguity_margin = 0.5;     // second-best/best score ratio below 1/(this) → ambiguous
  bool use_continuity = true;
};

struct CarrierLabel {
  std::array<int, kMaxCarrierMarkers> stray{};  // index into the strays, −1 = missing
  int count = 0;                                // markers in the definition
  int visible = 0;                              // markers assigned
  bool valid = false;                           // visible ≥ 3
  bool ambiguous = false;                       // another assignment fits nearly as well
  bool from_continuity = false;                 // found by the previous-frame shortcut
  double distance_rms_mm = 0;                   // RMS pairwise-distance error of the assignment
};

struct LabelingResult {
  std::array<CarrierLabel, kMaxCarriers> carriers{};
  int carrier_count = 0;
  int unassigned = 0;  // strays left over (phantoms, other objects)
};
static_assert(sizeof(CarrierLabel) <= 64, "CarrierLabel is a hot-path record; keep it small");

class StrayLabeler {
 public:
  // At most kMaxCarriers carriers, each one that requireTrackableCarrier accepts (carrier.h);
  // throws romscope::Error (ErrorKind::Input) naming the carrier otherwise.
  StrayLabeler(std::vector<CarrierDefinition> carriers, LabelingOptions options = {});

  // Label one frame of strays (≤ kMaxStrays, in any order). Uses and updates the previous frame.
  LabelingResult label(std::span<const Eigen::Vector3d> strays);
  // Forget the previous frame (after a gap or a reconnect).
  void reset();
  // Fill a carrier's observation from a labeling result.
  CarrierObservation observation(const LabelingResult& result, int carrier,
                                 std::span<const Eigen::Vector3d> strays) const;

  const std::vector<CarrierDefinition>& carriers() const { return carriers_; }

 private:
  // One assignment of strays to a carrier's definition markers.
  struct Assignment {
    std::array<int, kMaxCarrierMarkers> stray{};  // −1 = missing
    double error = 0;                             // Σ (measured − definition distance)², mm²
    double cost = 0;                              // error + missing-marker penalties
    int pairs = 0;                                // assigned pairs summed in error
    int visible = 0;
    std::uint64_t used = 0;  // bit s: stray s is assigned
    bool found = false;
  };
  // A non-coplanar quadruple of definition markers and the sign of its triple product.
  struct Quad {
    std::array<std::int8_t, 4> m{};
    std::int8_t sign = 0;
  };
  struct Search;  // backtracking state (labeling.cpp)

  void computeDistances(std::span<const Eigen::Vector3d> strays);
  Assignment search(int carrier, std::span<const Eigen::Vector3d> strays, std::uint64_t allowed,
                    double bound, const Assignment* distinct_from) const;
  void descend(Search& s, int marker, std::uint64_t used, int missing, double error,
               int pairs) const;
  void leaf(Search& s, std::uint64_t used, int missing, double error, int pairs) const;
  int handedness(int carrier, const std::array<int, kMaxCarrierMarkers>& stray,
                 std::span<const Eigen::Vector3d> strays) const;
  bool continuity(int carrier, std::span<const Eigen::Vector3d> strays, std::uint64_t taken,
                  Assignment& out) const;
  void resolveConflicts(std::span<const int> pending, std::span<const Eigen::Vector3d> strays,
                        std::uint64_t allowed, std::array<Assignment, kMaxCarriers>& chosen) const;

  std::vector<CarrierDefinition> carriers_;
  LabelingOptions options_;
  // per carrier: definition distance matrix and the previous frame's marker positions
  std::array<std::array<std::array<double, kMaxCarrierMarkers>, kMaxCarrierMarkers>, kMaxCarriers>
      distance_{};
  std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, kMaxCarriers> previous_{};
  std::array<std::array<bool, kMaxCarrierMarkers>, kMaxCarriers> previous_seen_{};
  std::array<bool, kMaxCarriers> has_previous_{};
  std::array<bool, kMaxCarriers> previous_ambiguous_{};  // continuity inherits the identity
  // accepted squared-distance window per definition pair: [(d − tol)², (d + tol)²]
  std::array<std::array<std::array<double, kMaxCarrierMarkers>, kMaxCarrierMarkers>, kMaxCarriers>
      low2_{}, high2_{};
  std::array<int, kMaxCarriers> count_{};
  // robust non-coplanar quadruples per carrier, most robust first (C(8,4) = 70 at most)
  std::array<std::array<Quad, 70>, kMaxCarriers> quads_{};
  std::array<int, kMaxCarriers> quad_count_{};
  double penalty_ = 0;  // cost of one missing marker, mm²
  // per-frame scratch (no allocation in label()): squared stray pairwise distances
  std::array<std::array<double, kMaxStrays>, kMaxStrays> stray_d2_{};
};

// Warnings for a carrier definition that cannot be labeled reliably: two pairwise distances
// closer than 2·tolerance (the markers can be confused), a distance-preserving relabeling
// (symmetry: equilateral, square, mirror-symmetric layouts), collinear first three markers,
// markers closer than 10 mm. Empty when the definition is sound.
std::vector<std::string> checkCarrierDefinition(const CarrierDefinition& carrier,
                                                double distance_tolerance_mm = 2.0);

}  // namespace romscope
