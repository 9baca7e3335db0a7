#pragma once
// Carrier poses from the labeled markers of a trial (TRC), for calibration.
#include <optional>
#include <vector>

#include "core/calibration/functional.h"
#include "core/io/trc.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct TrialPose {
  PoseSample pose;  // the carrier frame (carrierFrame of the layout) in the trial's coordinates
  double rms_mm = 0;
};

// The pose of a carrier in frames [begin, end): nullopt where fewer than 3 of its markers are
// seen or they are ill-conditioned. columns are the markers' TRC columns in layout order.
std::vector<std::optional<TrialPose>> carrierPoses(const TrcData& trial,
                                                   const std::vector<std::size_t>& columns,
                                                   const CarrierDefinition& layout,
                                                   std::size_t begin, std::size_t end);

}  // namespace romscope
