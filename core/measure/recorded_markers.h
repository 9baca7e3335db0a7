#pragma once
// A recording's raw tracker frames labeled to carriers, as marker trajectories: what `export`
// and `convert` of a .rsrec write as TRC or C3D. The recording is read frame by frame (an hour
// is 216,000 records; held whole it would be ~400 MB), each frame's strays labeled by geometry
// (FrameObserver) in file order, since the labeler carries its continuity from frame to frame.
#include <filesystem>
#include <vector>

#include "core/io/marker_set.h"
#include "core/io/recording.h"
#include "core/io/trc.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct RecordedMarkers {
  TrcData trc;  // labels from the marker set; NaN where a marker was not seen
  RecordingScan scan;
};

// The columns are set's carriers' labels, the coordinates those observed for defs (the same
// file's carriers, in order). Times are the host clock from the first frame, made strictly
// increasing (TRC times must increase); frame numbers the tracker's. Throws InputError for a
// file that is not a recording.
RecordedMarkers labelRecording(const std::filesystem::path& recording, const MarkerSet& set,
                               const std::vector<CarrierDefinition>& defs);

}  // namespace romscope
