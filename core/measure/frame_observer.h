#pragma once
// From a raw tracker frame to carrier observations: strays are labeled to the carriers by
// geometry (tracking/labeling.h); a carrier the tracker follows itself as a tool (its .rom made
// from the carrier) is placed from the tool's transform instead.
#include <optional>
#include <vector>

#include "core/tracking/carrier.h"
#include "core/tracking/labeling.h"
#include "core/tracking/tracker_frame.h"

namespace romscope {

class FrameObserver {
 public:
  // carriers: the carriers to observe, in the order observations are returned. tool_of[i]: the
  // index in the frame's tool list that tracks carrier i, or −1 to label it from the strays.
  FrameObserver(std::vector<CarrierDefinition> carriers, std::vector<int> tool_of = {},
                LabelingOptions options = {});
  // Fills one observation per carrier; returns the labeling result for the stray carriers.
  const LabelingResult& observe(const TrackerFrame& frame, std::vector<CarrierObservation>* out);
  void reset() { labeler_.reset(); }
  int strayCarrierIndex(int carrier) const;  // its index in the labeling result, −1 for a tool

 private:
  std::vector<CarrierDefinition> carriers_;
  std::vector<int> tool_of_;
  std::vector<int> stray_index_;  // carrier → index among the stray-labeled carriers
  StrayLabeler labeler_;
  LabelingResult last_;
  std::vector<Eigen::Vector3d> strays_;
};

}  // namespace romscope
