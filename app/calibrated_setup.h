#pragma once
// What analyze and measure take from an anatomical calibration for one joint: the pipeline's
// configuration (the calibrated carrier layouts, their anatomical frames, the gate), the data
// labels of the two carriers' markers, the neutral for --zero static (the carriers placed at the
// calibration's static pose) and a one-line description for the summary.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/measure/pipeline.h"

namespace romscope::app {

struct CalibratedCarriers {
  PipelineConfig config;
  std::vector<std::string> proximal_labels, distal_labels;
  // zero "static": (distal, proximal) observations at the static pose; none for "anatomical"
  std::optional<std::pair<CarrierObservation, CarrierObservation>> static_neutral;
  std::string description;  // "calibration CAL.json (femur → tibia, anatomical zero, gate …)"
};

// zero: "anatomical" or "static". Throws InputError (the file) and CalibrationError (a segment
// the calibration lacks for this joint and side).
CalibratedCarriers loadCalibratedCarriers(const std::string& path, const JointPreset& preset,
                                          const std::string& zero,
                                          std::optional<double> max_residual_mm);

// A carrier's observation at its static pose: its layout placed by the calibration.
CarrierObservation staticObservation(const SegmentCalibration& segment);

}  // namespace romscope::app
