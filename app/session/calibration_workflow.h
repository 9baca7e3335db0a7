#pragma once
// The visualiser's live calibration with a pointer, for the exam's joint: pivot the pointer,
// digitise the joint's landmarks (guided: the next missing one is armed by itself), record the
// functional movement, compute the calibration. No window here (the Calibration panel draws it;
// the tests drive it): the exam session feeds it the carriers' and the pointer's poses.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/live_calibration.h"
#include "core/calibration/pivot.h"
#include "core/calibration/pointer_file.h"
#include "core/joints/catalogue.h"
#include "core/sim/exam_model.h"

namespace romscope::app {

class CalibrationWorkflow {
 public:
  // The exam's two carriers on the joint's segments, and the pointer (its tip may be missing:
  // then pivot first).
  void begin(Joint joint, Side side, const CarrierDefinition& proximal,
             const CarrierDefinition& distal, PointerDefinition pointer);
  bool active() const { return pointer_.has_value(); }
  void end();

  void update(double time_s, const std::optional<PoseSample>& proximal,
              const std::optional<PoseSample>& distal, const std::optional<PoseSample>& pointer);

  // Pivot: collect pointer poses, then solve (the tip is stored in the pointer).
  void startPivot();
  std::string finishPivot();  // a result line, or the error
  bool pivoting() const { return pivoting_; }
  int pivotFrames() const { return static_cast<int>(pivot_poses_.size()); }
  const std::optional<PivotResult>& pivot() const { return pivot_; }
  const std::optional<PointerDefinition>& pointer() const { return pointer_; }

  // Landmarks (calibrationLandmarks order) and the live model; nullptr until the tip is known.
  const std::vector<std::string>& landmarks() const { return landmarks_; }
  LiveCalibration* live() { return live_ ? &*live_ : nullptr; }
  const LiveCalibration* live() const { return live_ ? &*live_ : nullptr; }
  bool guided = true;  // arm the next missing landmark when one is taken
  void arm(const std::string& key);
  // The joint's functional movement, if it has one (hip/shoulder SCoRE, knee/elbow SARA).
  bool hasFunctional() const;
  Joint joint() const { return joint_; }
  Side side() const { return side_; }

  // Follows the built-in emulator's examiner through its calibration session at session time t:
  // pivots during its pivot, records its functional movement, and once its exam has begun
  // returns the computed calibration (or sets *error). Landmarks are taken by the guided order.
  std::optional<Calibration> follow(const CalibrationSchedule& schedule, double t,
                                    std::string* message);

  // The calibration, or nullopt with *error set.
  std::optional<Calibration> compute(std::string* error) const;

 private:
  void armNextMissing();
  Joint joint_ = Joint::Elbow;
  Side side_ = Side::Right;
  MarkerSet set_;
  std::optional<PointerDefinition> pointer_;
  std::optional<LiveCalibration> live_;
  std::vector<std::string> landmarks_;
  bool pivoting_ = false;
  std::vector<PoseSample> pivot_poses_;
  std::optional<PivotResult> pivot_;
};

}  // namespace romscope::app
