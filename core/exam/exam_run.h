#pragma once
// The exam as a state machine, fed frame by frame by every front end (visualiser, measure, demo,
// replay): the neutral capture under the one stillness rule, then trials, each giving the ROM of
// every direction it covers, with the predicted SD at the extremes and the valid fraction.
//
//   NeedsNeutral --captureNeutral()--> CapturingNeutral --(window still)--> Ready
//   Ready --startTrial()--> Trial --stopTrial()--> Ready      (captureNeutral() again at any time)
//
// A pipeline that needs no neutral (two calibrated carriers read from the anatomical zero) starts
// in Ready.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/exam/direction.h"
#include "core/exam/exam_record.h"
#include "core/exam/stillness.h"
#include "core/exam/trial_trace.h"
#include "core/measure/pipeline.h"

namespace romscope {

enum class ExamPhase { NeedsNeutral, CapturingNeutral, Ready, Trial };
std::string_view examPhaseName(ExamPhase phase);

struct TrialSpec {
  Side side = Side::Right;
  ExamMode mode = ExamMode::Active;
  std::vector<Direction> directions;  // empty: every direction of the preset
  std::map<std::string, int> muscle;  // direction slug → M0–M5
  std::string started_at;             // ISO 8601 UTC; empty: now
};

// The extent of one clinical angle over a trial, with the predicted SD at each extreme.
struct TrialExtent {
  RomExtent extent;
  double sd_at_min_deg = 0, sd_at_max_deg = 0;
};

class ExamRun {
 public:
  // Directions come from the config's preset; without one (a custom sequence) there are none,
  // and trials still record the extents.
  explicit ExamRun(PipelineConfig config, StillnessRule rule = {});

  MeasurementPipeline& pipeline() { return *pipeline_; }
  const MeasurementPipeline& pipeline() const { return *pipeline_; }
  const JointPreset& preset() const { return *pipeline_->config().preset; }  // with a preset
  const std::vector<Direction>& directions() const { return directions_; }

  // One frame through the pipeline; feeds the neutral window or the running trial. While the
  // neutral is being captured frames read invalid (NoNeutral), even over an earlier neutral.
  const AngleFrame& process(const CarrierObservation& distal, const CarrierObservation* proximal,
                            long frame_number, double time_s);
  const AngleFrame& last() const { return last_; }

  // The neutral: the mean of the first still window from now on. A neutral given from outside
  // (a calibration's static pose) goes straight into the pipeline and ends in Ready.
  void captureNeutral();
  void setNeutral(const CarrierObservation& distal, const CarrierObservation* proximal);
  ExamPhase phase() const { return phase_; }
  double neutralProgress() const;
  double neutralMotionDeg() const { return window_.motionDeg(); }
  const StillnessRule& stillnessRule() const { return window_.rule(); }

  // Trials (need Ready). stopTrial() returns one measurement per direction of the trial, trial
  // numbers not yet assigned (appendTrial numbers them); directions never reached still give a
  // measurement (ROM 0, valid_fraction shows why). startTrial returns false outside Ready and
  // throws InputError for a direction whose angle or plane angle is not one of the joint's.
  bool startTrial(TrialSpec spec);
  std::vector<Measurement> stopTrial();
  bool trialRunning() const { return phase_ == ExamPhase::Trial; }
  const std::array<TrialExtent, 3>& trialExtents() const { return extents_; }
  long trialFrames() const { return trial_frames_; }
  // The angle–time trace of the running trial, or of the last one once stopped.
  const TrialTrace& trialTrace() const { return trace_.trace(); }

 private:
  void feedNeutral(const CarrierObservation& distal, const CarrierObservation* proximal,
                   double time_s);
  void addToTrial(const AngleFrame& frame, long frame_number, double time_s);

  std::unique_ptr<MeasurementPipeline> pipeline_;
  std::vector<Direction> directions_;
  Joint joint_ = Joint::Neck;  // the preset's: which readings note (2) confines
  StillnessWindow window_;
  ExamPhase phase_ = ExamPhase::NeedsNeutral;
  AngleFrame last_;
  double time_s_ = 0;
  long frames_seen_ = 0;
  TrialSpec trial_;
  std::array<TrialExtent, 3> extents_{};
  TraceBuilder trace_;
  std::vector<TrialExtent> plane_extents_;  // per trial direction; used by those read in a plane
  long trial_frames_ = 0, trial_valid_ = 0;
  double trial_start_s_ = 0, trial_end_s_ = 0;
  bool trial_clock_ = false;  // trial_start_s_ is set (else the trial's first frame sets it)
};

// Appends one trial's measurements, numbering each (side, direction, mode) after those present.
void appendTrial(std::vector<Measurement>* exam, std::vector<Measurement> trial);
// The same, with the trial's trace (kept when the trial measured anything).
void appendTrial(std::vector<Measurement>* measurements, std::vector<TrialTrace>* traces,
                 std::vector<Measurement> trial, const TrialTrace& trace);

}  // namespace romscope
