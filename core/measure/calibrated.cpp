#include "core/measure/calibrated.h"

#include "core/calibration/calibration_error.h"

namespace romscope {

std::optional<MissingSegment> missingSegment(const Calibration& cal, const JointPreset& preset) {
  const auto [ps, ds] = jointSegments(preset.joint);
  for (const Segment seg : {ps, ds}) {
    const auto side = segmentSide(seg, preset.side);
    if (!cal.find(seg, side)) return MissingSegment{seg, side};
  }
  return std::nullopt;
}

CalibratedJoint calibratedJoint(const Calibration& cal, const JointPreset& preset,
                                bool anatomical_zero, std::optional<double> max_residual_mm) {
  if (const auto missing = missingSegment(cal, preset)) {
    const std::string segment(segmentName(missing->segment));
    throw CalibrationError(
        "the calibration has no " +
        (missing->side ? std::string(sideName(*missing->side)) + " " : std::string()) + segment +
        ", which the " + preset.name + " needs (calibrate a carrier with \"segment\": \"" +
        segment + "\")");
  }
  const auto [ps, ds] = jointSegments(preset.joint);
  CalibratedJoint out;
  out.proximal = cal.find(ps, segmentSide(ps, preset.side));
  out.distal = cal.find(ds, segmentSide(ds, preset.side));
  out.config.preset = preset;
  out.config.sequence = preset.sequence;
  out.config.proximal = out.proximal->layout;
  out.config.distal = out.distal->layout;
  out.config.anatomy =
      AnatomicalAlignment{out.distal->anatomical.R, out.proximal->anatomical.R, anatomical_zero};
  FrameGate gate{cal.gate_residual_mm, cal.gate_distance_mm};
  if (max_residual_mm) gate = {*max_residual_mm, 2.0 * *max_residual_mm};
  out.config.gate = gate;
  out.proximal_labels = out.proximal->labels;
  out.distal_labels = out.distal->labels;
  return out;
}

}  // namespace romscope
