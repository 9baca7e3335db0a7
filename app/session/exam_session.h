#pragma once
// The visualiser's model of one exam, fed frame by frame from the frame loop: label → fit →
// the core exam (core/exam: the neutral under the one stillness rule, trials per direction) →
// angles, the plot buffers and the technician's marker diagnostics. No window, GL or ImGui here,
// so the same object is driven by the GUI, the screenshot run and the tests.
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/session/calibration_workflow.h"
#include "core/acquisition/ring_buffer.h"
#include "core/calibration/calibration.h"
#include "core/calibration/pointer_file.h"
#include "core/exam/exam_run.h"
#include "core/joints/catalogue.h"
#include "core/measure/calibration_fit.h"
#include "core/measure/frame_observer.h"
#include "core/measure/pipeline.h"
#include "core/measure/rom.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::app {

// What the Exam panel edits; applying it rebuilds the pipeline.
struct ExamSettings {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  AngleMode mode = AngleMode::Isb;  // Paper: the seed paper's single-carrier Z-Y-X
  bool two_carrier = true;
  std::optional<EulerSequence> custom_sequence;  // set: raw angles of this sequence, no preset
  std::vector<CarrierDefinition> carriers;       // the carriers on the subject
  int distal = 1;                                // index into carriers
  int proximal = 0;                              // index into carriers (two-carrier mode)
  // the stillness rule of the neutral (core/exam/stillness.h): still time it averages, and
  // the motion that restarts the window
  double neutral_seconds = StillnessRule{}.window_s;
  double stillness_limit_deg = StillnessRule{}.limit_deg;
  double noise_mm = 0.25;    // 3D RMS marker noise for the predicted SD
  double plot_seconds = 60;  // history the plot buffers hold
  // An anatomical calibration (CAL.json): with an ISB preset the carriers and angles come from it
  std::shared_ptr<const Calibration> calibration;
  std::string calibration_path;
  bool anatomical_zero = true;  // false: zero = the calibration's static pose
  // A pointer on the subject's side of the tracker: live calibration (Calibration panel)
  std::optional<PointerDefinition> pointer;
};
ExamSettings defaultExamSettings();  // the emulator's subject: elbow, right, its two carriers

enum class NeutralState { None, Capturing, Ready };

// Per-marker diagnostics for the Markers panel.
struct MarkerDiagnostic {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  int carrier = -1;  // index into ExamSettings::carriers, −1 = unlabelled
  int marker = -1;   // index in the carrier's definition
  double residual_mm = std::numeric_limits<double>::quiet_NaN();
  bool out_of_volume = false;
};

struct CarrierDiagnostic {
  std::string name;
  int visible = 0, count = 0;
  bool valid = false, ambiguous = false, ill_conditioned = false;
  bool slipped = false;        // the residual jumped well above its recent level
  double rms_mm = 0;           // rigid-fit residual
  double distance_rms_mm = 0;  // inter-marker distance error against the definition
  std::array<double, kMaxCarrierMarkers> distance_error_mm{};  // per marker: worst pair error
  std::array<bool, kMaxCarrierMarkers> visible_now{};
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // fitted carrier axes (tracker frame)
  Eigen::Vector3d origin_mm = Eigen::Vector3d::Zero();
  // visibility history: one byte per recent frame, bit i = marker i seen
  std::deque<std::uint8_t> history;
};

class ExamSession {
 public:
  static constexpr std::size_t kHistoryFrames = 240;  // visibility strip: 4 s at 60 Hz

  explicit ExamSession(ExamSettings settings = defaultExamSettings());
  void apply(ExamSettings settings);  // rebuild everything; drops the neutral and the ROM
  const ExamSettings& settings() const { return settings_; }
  const std::optional<JointPreset>& preset() const { return preset_; }
  const EulerSequence& sequence() const { return run_->pipeline().sequence(); }
  // the ISB preset of the joint (posing, teaching), whatever angles are shown
  const JointPreset& isbPreset() const { return isb_preset_; }

  // One tracker frame (the frame loop drains the queue into this).
  void process(const TrackerFrame& frame);
  void resetClock() { t0_ns_ = -1; }
  // A replay jumped: the plots restart and labeling forgets the previous frame.
  void discontinuity();

  // Neutral capture: restarts while the subject moves, finishes after neutral_seconds still.
  void captureNeutral();
  NeutralState neutralState() const;
  double neutralProgress() const { return run_->neutralProgress(); }  // 0..1 of the still window
  double neutralMotionDeg() const { return run_->neutralMotionDeg(); }
  double neutralStillnessDeg() const { return neutral_stillness_deg_; }

  // The exam: a trial of every direction between start and stop (needs a neutral); the ROM
  // table fills while it runs and holds after. Each stopped trial adds its measurements (one
  // per direction, of settings().side in trialMode()), kept across apply() until cleared.
  void startExam();
  void stopExam();
  bool examRunning() const { return run_->trialRunning(); }
  const RomCapture& rom() const { return rom_; }
  ExamMode trialMode() const { return trial_mode_; }
  void setTrialMode(ExamMode mode) { trial_mode_ = mode; }
  const std::vector<Measurement>& measurements() const { return measurements_; }
  const std::vector<TrialTrace>& traces() const { return traces_; }  // one per trial
  void clearMeasurements() {
    measurements_.clear();
    traces_.clear();
    side_calibration_ = {};
  }
  // The calibration a side's trials were measured with; nullopt before its first trial. A trial
  // with another calibration on the same side is refused (its ROM would mix two frames).
  const std::optional<CalibrationUsed>& trialCalibration(Side side) const {
    return side_calibration_[static_cast<std::size_t>(side)];
  }
  const std::string& trialRefusal() const { return trial_refusal_; }  // why startExam() did not
  const ExamRun& run() const { return *run_; }

  // Latest results.
  const AngleFrame& last() const { return last_; }
  bool hasFrame() const { return frames_ > 0; }
  const std::optional<Eigen::Matrix3d>& jointRotation() const { return joint_rotation_; }
  double timeS() const { return time_s_; }
  std::uint32_t deviceFrame() const { return device_frame_; }
  // the last frame as the tracker sent it (its tools' marker information, for the Markers panel)
  const TrackerFrame& lastTrackerFrame() const { return last_tracker_frame_; }
  std::uint64_t frames() const { return frames_; }
  const std::vector<MarkerDiagnostic>& markers() const { return markers_; }
  const std::vector<CarrierDiagnostic>& carriers() const { return carrier_diag_; }
  int unassignedStrays() const { return unassigned_; }

  // Plot buffers of the three angles shown (clinical with a preset, raw otherwise); NaN = invalid.
  const TimeSeries& series(int k) const { return series_[static_cast<std::size_t>(k)]; }
  // Names of the three angles as shown (clinical or "a1 (Z)" …).
  std::string angleName(int k, bool chinese) const;
  const ClinicalAngle* clinical(int k) const;  // nullptr without a preset
  // Whether the angles shown are anatomical (a calibration applies to this joint), and why not.
  bool calibrated() const { return calibrated_; }
  // Live calibration with the pointer (active while ExamSettings::pointer is set).
  CalibrationWorkflow& workflow() { return workflow_; }
  const CalibrationWorkflow& workflow() const { return workflow_; }
  const std::optional<PoseSample>& pointerPose() const { return pointer_pose_; }
  const std::string& calibrationMessage() const { return calibration_message_; }
  // A calibration whose carriers do not fit the markers in view (its residual gate over the
  // first second with markers in view, core/measure/calibration_fit.h) is refused: the angles
  // go back to the uncalibrated ones and this says why, until another calibration is applied.
  const std::optional<CalibrationMisfit>& calibrationRefusal() const {
    return calibration_refusal_;
  }

 private:
  void rebuild();
  // The calibrated pipeline for the preset; false (with a message) when it does not apply.
  bool applyCalibration(PipelineConfig* config);
  void readyFromCalibration();
  void checkCalibrationFit(const TrackerFrame& frame);
  void updateDiagnostics(const TrackerFrame& frame, const LabelingResult& labels);
  void updateMarkerDiagnostics(const TrackerFrame& frame, const LabelingResult& labels);
  void updateCarrierDiagnostic(int c, const LabelingResult& labels);
  bool slipped(int c, double rms_mm);

  ExamSettings settings_;
  std::optional<JointPreset> preset_;
  JointPreset isb_preset_;
  std::unique_ptr<ExamRun> run_;  // the pipeline, the neutral and the trial
  std::unique_ptr<FrameObserver> observer_;
  std::vector<int> observed_carrier_;  // observation index → carrier index
  std::vector<CarrierObservation> obs_;
  AngleFrame last_;
  std::optional<Eigen::Matrix3d> joint_rotation_;
  std::array<TimeSeries, 3> series_;
  RomCapture rom_;  // the shown table: the clinical angles over the latest trial
  ExamMode trial_mode_ = ExamMode::Active;
  std::vector<Measurement> measurements_;
  std::vector<TrialTrace> traces_;
  CalibrationUsed calibration_used_;  // what the trials now run with (CAL.json as applied)
  std::array<std::optional<CalibrationUsed>, 2> side_calibration_;  // by Side
  std::string trial_refusal_;
  double neutral_stillness_deg_ = 0;

  std::int64_t t0_ns_ = -1;
  double time_s_ = 0;
  std::uint32_t device_frame_ = 0;
  TrackerFrame last_tracker_frame_;
  std::uint64_t frames_ = 0;
  std::vector<MarkerDiagnostic> markers_;
  std::vector<CarrierDiagnostic> carrier_diag_;
  std::vector<std::array<double, 30>> residual_recent_;  // per carrier, for the slip detector
  std::vector<int> residual_head_;
  int unassigned_ = 0;
  bool calibrated_ = false;
  std::string calibration_message_;
  std::optional<CalibrationFitCheck> fit_check_;  // while the applied calibration is on trial
  std::optional<CalibrationMisfit> calibration_refusal_;
  std::shared_ptr<const Calibration> refused_calibration_;  // settings_.calibration, refused
  ExamSettings uncalibrated_;  // the carriers as given, before the calibration replaced them
  RigidFrame static_distal_, static_proximal_;
  CalibrationWorkflow workflow_;
  std::optional<PoseSample> pointer_pose_;
  void feedWorkflow();
};

}  // namespace romscope::app
