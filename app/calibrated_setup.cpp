#include "app/calibrated_setup.h"

#include "core/calibration/calibration_file.h"
#include "core/measure/calibrated.h"

namespace romscope::app {

CarrierObservation staticObservation(const SegmentCalibration& s) {
  CarrierObservation obs;
  obs.count = static_cast<int>(s.layout.markers_mm.size());
  for (std::size_t i = 0; i < s.layout.markers_mm.size(); ++i) {
    obs.visible[i] = true;
    obs.position_mm[i] = s.static_pose.toParent(s.layout.markers_mm[i]);
  }
  return obs;
}

CalibratedCarriers loadCalibratedCarriers(const std::string& path, const JointPreset& preset,
                                          const std::string& zero,
                                          std::optional<double> max_residual_mm) {
  const Calibration cal = loadCalibration(path);
  const bool anatomical = zero == "anatomical";
  const CalibratedJoint cj = calibratedJoint(cal, preset, anatomical, max_residual_mm);
  CalibratedCarriers out;
  out.config = cj.config;
  out.proximal_labels = cj.proximal_labels;
  out.distal_labels = cj.distal_labels;
  if (!anatomical)
    out.static_neutral = std::pair{staticObservation(*cj.distal), staticObservation(*cj.proximal)};
  out.description = "calibration " + path + " (" + cj.proximal->carrier + " → " +
                    cj.distal->carrier + ", " +
                    (anatomical ? "anatomical zero" : "static-pose zero") + ", gate " +
                    std::to_string(out.config.gate->max_residual_mm).substr(0, 4) + " mm)";
  return out;
}

}  // namespace romscope::app
