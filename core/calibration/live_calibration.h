#pragma once
// Calibration with a pointer, live (docs/cli.md §1): each frame brings the
// poses of the marker set's carriers and of the pointer; a landmark is digitised when the tip is
// held still for hold_s (or at once, on a key) and stored in the frame of every carrier seen at
// that moment; functional movements are recorded as pose pairs with their range covered; then
// the same second half as `calibrate` (joint centres, axes, anatomical frames) gives CAL.json.
// No window here: the visualiser's Calibration panel and the tests drive it.
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/calibration/functional.h"
#include "core/calibration/pointer_file.h"

namespace romscope {

// The landmarks to digitise for a joint, in the order a technician (or the emulator's examiner)
// touches them: the two segments' own, and the others their frames use (the pelvic landmarks for
// a femur's Harrington hip centre, the epicondyles for the forearm, the styloids for the hand).
// The glenohumeral centre (GH) cannot be palpated: it is listed last for the humerus, to be
// pointed at as an estimate (about 5 cm below the acromion's lateral edge, centred in the arm's
// depth) unless a functional shoulder trial (which needs a thorax carrier) replaces it.
std::vector<std::string> calibrationLandmarks(Joint joint, Side side);

struct DigitisedLandmark {
  std::string key;                                    // "LE_R"
  std::map<std::string, Eigen::Vector3d> in_carrier;  // carrier name → tip in its frame
  double spread_mm = 0;                               // RMS of the tip about its mean while held
  int samples = 0;
};

struct LiveCalibrationOptions {
  double hold_s = 0.5;    // a still tip for this long digitises the armed landmark
  // "still": each tip sample within this of the window's mean, in the touched segment's carrier
  // frame (sway does not count). 3 mm: a tip read in a carrier 300–450 mm away jitters 1–2 mm RMS
  // at the Polaris's 0.25 mm marker noise (the carrier's rotation noise times the distance), far
  // below the 15–20 mm of palpation itself.
  double still_mm = 3.0;
  // after a landmark is taken, the tip must move this far away before the next hold can begin
  // (so the next armed landmark is not taken where the last one was)
  double departure_mm = 10.0;
};

class LiveCalibration {
 public:
  // The marker set's carriers with a segment and a layout (markers_mm) take part; the pointer
  // needs its tip (pivot-calibrated).
  LiveCalibration(MarkerSet set, PointerDefinition pointer, LiveCalibrationOptions options = {});

  // One frame: carriers[i] is the pose of the marker set's carrier i (nullopt when not seen).
  void update(double time_s, std::span<const std::optional<PoseSample>> carriers,
              const std::optional<PoseSample>& pointer);

  // Digitisation: arm a landmark; it is taken when the tip has been still for hold_s.
  void arm(const std::string& key);
  void digitiseNow();  // the armed landmark from the last samples (a key press)
  const std::optional<std::string>& armed() const { return armed_; }
  double holdProgress() const;  // 0..1 of the still window for the armed landmark
  const std::map<std::string, DigitisedLandmark>& landmarks() const { return landmarks_; }
  void forget(const std::string& key) { landmarks_.erase(key); }
  // The live tip in a carrier's frame (nullopt when the pointer or the carrier is not seen).
  std::optional<Eigen::Vector3d> tipIn(const std::string& carrier) const;

  // Functional movements of one joint (hip/shoulder: SCoRE; knee/elbow: SARA).
  void startFunctional(Joint joint, Side side);
  void stopFunctional();
  bool recordingFunctional() const { return recording_.has_value(); }
  double functionalSpanDeg() const;  // motion covered so far by the recording one
  int functionalFrames() const;

  // The calibration from everything digitised and recorded; throws CalibrationError.
  Calibration compute() const;
  const MarkerSet& markerSet() const { return set_; }

 private:
  struct Recording {
    Joint joint;
    Side side;
    std::vector<PoseSample> proximal, distal;
  };
  int carrierIndex(Segment segment, std::optional<Side> side) const;
  void finishHold();

  MarkerSet set_;
  PointerDefinition pointer_;
  LiveCalibrationOptions options_;
  std::vector<std::optional<PoseSample>> last_carriers_;
  std::optional<PoseSample> last_pointer_;
  std::optional<std::string> armed_;
  // the current still window: tip samples (tracker frame) and carriers' poses with them
  std::vector<Eigen::Vector3d> hold_tips_;
  std::vector<Eigen::Vector3d> hold_local_;  // the same tips in the touched bone's carrier frame
  std::optional<Eigen::Vector3d> last_taken_tip_;  // tracker frame; cleared once the tip left
  std::vector<std::vector<std::optional<PoseSample>>> hold_carriers_;
  double hold_start_s_ = 0, now_s_ = 0;
  std::map<std::string, DigitisedLandmark> landmarks_;
  std::optional<Recording> recording_;
  std::vector<Recording> functional_;
};

}  // namespace romscope
