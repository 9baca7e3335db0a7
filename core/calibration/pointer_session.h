#pragma once
// A recorded pointer session replayed through the visualiser's LiveCalibration
// (docs/cli.md §2.8, from a recorded pointer session): each frame's labelled observations
// (the marker set's carriers, then the pointer) are fitted to poses, the joint's landmarks are
// armed in the guided order (calibrationLandmarks) and each is taken on its 0.5 s hold, and the
// frames after the last landmark was taken are the functional movement (hip/shoulder SCoRE,
// knee/elbow SARA). A pointer turning in its divot (a pivot) is not a hold: its tip is still, the
// pointer is not. Labelling is the caller's (FrameObserver, as measure and the visualiser label).
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/live_calibration.h"
#include "core/calibration/pointer_file.h"
#include "core/tracking/carrier.h"

namespace romscope {

// A carrier's pose from its labelled observation, nullopt when fewer than 3 markers are seen or
// they are ill-conditioned: its carrier frame (carrierFrame of the layout, origin at marker 1)
// when carrier_frame, else the definition's own coordinates (a pointer's, where its tip is).
std::optional<PoseSample> observedPose(const CarrierDefinition& def, const CarrierObservation& obs,
                                       bool carrier_frame);

// Whether a joint has a functional movement (hip/shoulder: SCoRE; knee/elbow: SARA).
bool jointHasFunctional(Joint joint);

struct PointerSessionOptions {
  LiveCalibrationOptions live;
  // the pointer turning more than this within one hold window is pivoting, not held on skin
  double max_turn_deg = 10.0;
  double min_functional_deg = 20.0;  // FunctionalLimits::min_motion_deg
};

struct TakenLandmark {
  std::string key;
  double time_s = 0;  // from the session's first frame
};

struct PointerSessionSummary {
  int frames = 0;
  double duration_s = 0;
  std::vector<std::string> order;    // the guided order
  std::vector<TakenLandmark> taken;  // in the order taken
  int pointer_frames = 0;            // frames where the pointer was seen
  int pivot_frames = 0;              // … of those, turning in its divot (not a hold)
  bool functional = false;           // the joint has a functional movement
  double functional_start_s = 0;
  int functional_frames = 0;
  double functional_span_deg = 0;
};

class PointerSession {
 public:
  // The marker set's carriers with a segment need a layout; the pointer needs its tip (throws
  // CalibrationError naming what is missing).
  PointerSession(MarkerSet set, PointerDefinition pointer, Joint joint, Side side,
                 PointerSessionOptions options = {});
  // One frame: observations[i] for the marker set's carrier i, then the pointer's (last).
  void update(double time_s, std::span<const CarrierObservation> observations);
  // The calibration; throws CalibrationError for a landmark never held (naming the ones taken)
  // or too little functional motion after the last landmark.
  Calibration finish();
  const PointerSessionSummary& summary() const { return summary_; }
  const LiveCalibration& live() const { return live_; }

 private:
  bool pivoting(double time_s, const PoseSample& pointer);
  void armNextMissing();

  MarkerSet set_;
  PointerDefinition pointer_;
  Joint joint_;
  Side side_;
  PointerSessionOptions options_;
  LiveCalibration live_;
  std::deque<std::pair<double, Eigen::Matrix3d>> turns_;  // the pointer's recent orientations
  // the carriers when the last landmark was taken: the subject's static pose (CAL.json's)
  std::vector<std::optional<PoseSample>> static_poses_;
  std::optional<double> t0_;
  PointerSessionSummary summary_;
};

}  // namespace romscope
