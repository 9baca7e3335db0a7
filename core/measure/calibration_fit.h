#pragma once
// Whether a calibration's carriers are the ones in view: the residual gate it was made with
// (Calibration::gate_residual_mm, the pipeline's FrameGate) applied to the first frames in which
// the tracker sees markers. A calibration made for other carriers (another cluster, another
// subject's marker set) fails it in nearly every frame: its layouts do not fit the markers seen
// (the fit residual or an inter-marker distance is over the gate), or its layouts do not even
// label them (a carrier "occluded" although the tracker sees enough markers for both). Such a
// calibration is refused with the reason, so no front end shows "calibrated" angles of carriers
// it does not describe. Occlusions, phantoms and a moment out of view are a minority of frames
// and do not refuse it. Header only: the rule is a few comparisons on the pipeline's AngleFrame.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/measure/pipeline.h"

namespace romscope {

struct CalibrationFitRule {
  int frames = 60;  // frames with markers in view before the verdict (1 s at 60 Hz)
  double max_misfit_fraction = 0.5;  // more of them than this over the gate: refused
};

// Why a calibration was refused, as data, so that each front end words it in its language.
struct CalibrationMisfit {
  int frames = 0;                 // frames looked at
  int misfits = 0;                // of them, over the gate or not labelled by its layouts
  double gate_mm = 0;             // the calibration's residual gate
  double median_residual_mm = 0;  // of the misfit frames' worse carrier (0: none was fitted)
};

// The sentence in English (the command line); the visualiser words it through its translator.
inline std::string calibrationMisfitText(const CalibrationMisfit& m) {
  char text[360];
  if (m.median_residual_mm > 0)
    std::snprintf(text, sizeof text,
                  "the calibration does not fit the carriers in view: %d of %d frames fail its "
                  "residual gate of %.1f mm (median residual %.1f mm); it was made for other "
                  "carriers or another marker set",
                  m.misfits, m.frames, m.gate_mm, m.median_residual_mm);
  else
    std::snprintf(text, sizeof text,
                  "the calibration does not fit the carriers in view: its carrier layouts match "
                  "the markers seen in none of %d frames; it was made for other carriers or "
                  "another marker set",
                  m.frames);
  return text;
}

class CalibrationFitCheck {
 public:
  // markers_needed: markers both carriers' layouts hold; fewer seen is "not in view"
  CalibrationFitCheck(double gate_residual_mm, int markers_needed, CalibrationFitRule rule = {})
      : gate_mm_(gate_residual_mm), markers_needed_(markers_needed), rule_(rule) {}

  // One frame the calibrated pipeline processed; markers_seen: what the tracker reported.
  void add(const AngleFrame& frame, int markers_seen) {
    if (decided() || markers_seen < markers_needed_) return;
    ++frames_;
    const bool failed = frame.reason == InvalidReason::Residual ||
                        frame.reason == InvalidReason::Distance ||
                        frame.reason == InvalidReason::Occluded;
    if (!failed) return;
    ++misfits_;
    const double worse = std::max(frame.residual_distal_mm, frame.residual_proximal_mm);
    if (worse > 0) residuals_.push_back(worse);
  }

  bool decided() const { return frames_ >= rule_.frames; }
  // nullopt while undecided or when the calibration fits
  std::optional<CalibrationMisfit> misfit() const {
    if (!decided() ||
        misfits_ <= static_cast<int>(rule_.max_misfit_fraction * static_cast<double>(frames_)))
      return std::nullopt;
    std::vector<double> r = residuals_;
    double median = 0;
    if (!r.empty()) {
      std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
      median = r[r.size() / 2];
    }
    return CalibrationMisfit{frames_, misfits_, gate_mm_, median};
  }

 private:
  double gate_mm_;
  int markers_needed_;
  CalibrationFitRule rule_;
  int frames_ = 0, misfits_ = 0;
  std::vector<double> residuals_;
};

}  // namespace romscope
