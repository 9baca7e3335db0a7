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
#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/tracking/carrier.h"

namespace romscope {

struct LabelingOptions {
  double distance_tolerance_mm = 3.0;  // a pairwise distance may differ this much from definition
  double continuity_gate_mm = 20.0;    // max marker travel between frames for the continuity path
  double ambiguity_margin = 0.5;       // second-best/best score ratio below 1/(this) → ambiguous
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
  // At most kMaxCarriers carriers of 3..kMaxCarrierMarkers markers each.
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
  std::vector<CarrierDefinition> carriers_;
  LabelingOptions options_;
  // per carrier: definition distance matrix and the previous frame's marker positions
  std::array<std::array<std::array<double, kMaxCarrierMarkers>, kMaxCarrierMarkers>, kMaxCarriers>
      distance_{};
  std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, kMaxCarriers> previous_{};
  std::array<std::array<bool, kMaxCarrierMarkers>, kMaxCarriers> previous_seen_{};
  std::array<bool, kMaxCarriers> has_previous_{};
};

// Warnings for a carrier definition that cannot be labeled reliably: two pairwise distances
// closer than 2·tolerance (the markers can be confused), a distance-preserving relabeling
// (symmetry: equilateral, square, mirror-symmetric layouts), collinear first three markers,
// markers closer than 10 mm. Empty when the definition is sound.
std::vector<std::string> checkCarrierDefinition(const CarrierDefinition& carrier,
                                                double distance_tolerance_mm = 3.0);

}  // namespace romscope
