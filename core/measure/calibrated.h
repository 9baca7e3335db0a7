#pragma once
// A joint read through an anatomical calibration: the pipeline configuration (calibrated carrier
// layouts, their anatomical frames, the gate from the static trial) and the data labels of the
// two carriers' markers.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/measure/pipeline.h"

namespace romscope {

struct CalibratedJoint {
  PipelineConfig config;
  std::vector<std::string> proximal_labels, distal_labels;
  const SegmentCalibration* proximal = nullptr;
  const SegmentCalibration* distal = nullptr;
};

// A segment the joint reads that the calibration does not hold (e.g. the left humerus, from a
// calibration of the right arm), so that every front end can say which in its own language.
struct MissingSegment {
  Segment segment = Segment::Humerus;
  std::optional<Side> side;  // none for a midline segment
};
std::optional<MissingSegment> missingSegment(const Calibration& calibration,
                                             const JointPreset& preset);

// Throws CalibrationError naming the segment the calibration lacks for this joint and side.
// max_residual_mm overrides the calibration's gate (the distance gate scales with it).
CalibratedJoint calibratedJoint(const Calibration& calibration, const JointPreset& preset,
                                bool anatomical_zero, std::optional<double> max_residual_mm = {});

}  // namespace romscope
