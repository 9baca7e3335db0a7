#include "app/session/calibration_workflow.h"

#include <cstdio>

#include "core/calibration/calibration.h"
#include "core/calibration/calibration_error.h"

namespace romscope::app {

void CalibrationWorkflow::begin(Joint joint, Side side, const CarrierDefinition& proximal,
                                const CarrierDefinition& distal, PointerDefinition pointer) {
  joint_ = joint;
  side_ = side;
  const auto [ps, ds] = jointSegments(joint);
  set_ = MarkerSet{};
  set_.carriers.push_back({proximal, {}, ps, segmentSide(ps, side)});
  set_.carriers.push_back({distal, {}, ds, segmentSide(ds, side)});
  pointer_ = std::move(pointer);
  landmarks_ = calibrationLandmarks(joint, side);
  pivot_.reset();
  pivoting_ = false;
  pivot_poses_.clear();
  live_.reset();
  if (pointer_->tip_mm) {
    live_.emplace(set_, *pointer_);
    armNextMissing();
  }
}

void CalibrationWorkflow::end() {
  pointer_.reset();
  live_.reset();
  pivoting_ = false;
}

void CalibrationWorkflow::update(double time_s, const std::optional<PoseSample>& proximal,
                                 const std::optional<PoseSample>& distal,
                                 const std::optional<PoseSample>& pointer) {
  if (!active()) return;
  if (pivoting_ && pointer) pivot_poses_.push_back(*pointer);
  if (!live_) return;
  const std::optional<PoseSample> carriers[2] = {proximal, distal};
  const bool was_armed = live_->armed().has_value();
  live_->update(time_s, carriers, pointer);
  if (was_armed && !live_->armed() && guided) armNextMissing();
}

void CalibrationWorkflow::startPivot() {
  pivoting_ = true;
  pivot_poses_.clear();
}

std::string CalibrationWorkflow::finishPivot() {
  pivoting_ = false;
  try {
    pivot_ = solvePivot(pivot_poses_);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  pointer_->tip_mm = pivot_->tip_mm;
  pointer_->pivot =
      PivotRecord{pivot_->rms_mm, pivot_->max_mm, pivot_->rotation_deg, pivot_->frames, "", ""};
  live_.emplace(set_, *pointer_);
  armNextMissing();
  char line[160];
  std::snprintf(line, sizeof line, "pivot RMS %.2f mm (max %.2f), %d frames, %.0f° of rotation",
                pivot_->rms_mm, pivot_->max_mm, pivot_->frames, pivot_->rotation_deg);
  return line;
}

void CalibrationWorkflow::arm(const std::string& key) {
  if (live_) live_->arm(key);
}

void CalibrationWorkflow::armNextMissing() {
  for (const auto& key : landmarks_)
    if (!live_->landmarks().count(key)) {
      live_->arm(key);
      return;
    }
}

bool CalibrationWorkflow::hasFunctional() const {
  return joint_ == Joint::Hip || joint_ == Joint::Shoulder || joint_ == Joint::Knee ||
         joint_ == Joint::Elbow;
}

std::optional<Calibration> CalibrationWorkflow::follow(const CalibrationSchedule& plan, double t,
                                                       std::string* message) {
  if (!active()) return std::nullopt;
  if (plan.pivot.contains(t) && !pivoting_ && !live_) startPivot();
  if (t > plan.pivot.end_s() && pivoting_) *message = finishPivot();
  if (!live_) return std::nullopt;
  if (plan.functional_joint && plan.functional.contains(t) && !live_->recordingFunctional())
    live_->startFunctional(joint_, side_);
  if (t > plan.functional.end_s() && live_->recordingFunctional()) live_->stopFunctional();
  if (t <= plan.exam.start_s + 0.5) return std::nullopt;
  auto cal = compute(message);
  if (cal) *message = "calibration computed and applied";
  return cal;
}

std::optional<Calibration> CalibrationWorkflow::compute(std::string* error) const {
  if (!live_) {
    *error = "pivot-calibrate the pointer first";
    return std::nullopt;
  }
  try {
    return live_->compute();
  } catch (const CalibrationError& e) {
    *error = e.what();
    return std::nullopt;
  }
}

}  // namespace romscope::app
