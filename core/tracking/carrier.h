#pragma once
// A carrier: a rigid set of marker balls strapped to one limb segment (docs/architecture.md §5.2).
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace romscope {

// Hot-path records are fixed size: a carrier has at most this many markers, a frame at most
// kMaxStrays unlabeled markers (the Polaris reports up to 50 passive strays).
inline constexpr int kMaxCarrierMarkers = 8;
inline constexpr int kMaxStrays = 50;
inline constexpr int kMaxCarriers = 4;

struct CarrierDefinition {
  std::string name;
  std::vector<Eigen::Vector3d> markers_mm;  // definition order; the first three define the frame
};

// Carrier frame from the first three markers: X = unit(m2 − m1), Z = unit(X × (m3 − m1)),
// Y = Z × X; columns X, Y, Z. nullopt when the three are (near) collinear or coincident.
std::optional<Eigen::Matrix3d> carrierFrame(std::span<const Eigen::Vector3d> markers);

// The one check that a carrier definition can be tracked (the file readers, the labeler and
// checkCarrierDefinition all use it): 3 to kMaxCarrierMarkers markers, finite coordinates, a
// carrier frame from the first three. nullopt when it can; else what is wrong, to follow the
// carrier's name: "has 2 markers; a carrier needs at least 3 and at most 8".
std::optional<std::string> carrierDefinitionProblem(const CarrierDefinition& carrier);

// Throws romscope::Error (ErrorKind::Input) "SOURCE: carrier "NAME" has …" when
// carrierDefinitionProblem finds one.
void requireTrackableCarrier(const CarrierDefinition& carrier, const std::string& source);

// Markers of one carrier in one frame, in definition order; visible[i] false = not seen.
struct CarrierObservation {
  std::array<Eigen::Vector3d, kMaxCarrierMarkers> position_mm{};
  std::array<bool, kMaxCarrierMarkers> visible{};
  int count = 0;  // markers in the definition
  int visibleCount() const;
};

// Pose of one carrier in one frame: the rotation of its carrier frame in tracker space.
struct CarrierPose {
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // carrier axes in tracker coordinates
  Eigen::Vector3d origin_mm = Eigen::Vector3d::Zero();  // marker 1 in tracker coordinates
  double rms_mm = 0;                                    // rigid-fit residual
  double conditioning = 0;
  int visible = 0;
  bool valid = false;  // ≥ 3 visible markers and a well-defined fit
};

}  // namespace romscope
