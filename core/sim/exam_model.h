#pragma once
// A simulated subject performing a ROM exam of one joint, seen by a Polaris as unlabeled strays.
//
// The script: hold neutral, then for flexion, ab/adduction and axial rotation in turn (those with a
// clinical norm) move to 90 % of the normal range in the positive direction and back, then the
// negative direction and back, with short holds. The proximal segment sways a few degrees (the
// two-carrier mode removes it). Markers get white noise, the order is shuffled, one distal marker
// is occluded for a while, and phantom reflections appear now and then. Ground truth travels with
// every frame.
//
// The segments are those of the synthetic skeleton (anatomical_subject.h jointSkeleton): the
// truth is the rotation between their ISB anatomical frames. The carriers may be strapped on off
// those axes (misalign_deg), as on a real limb; the examiner may hold a pointer whose tip rests in
// a divot while it is rotated about two axes (pivot calibration). examStaticTrial writes what a
// static calibration trial of this subject records: carriers plus skin markers on the landmarks.
// With calibration_session the examiner first calibrates with the pointer (CalibrationSchedule):
// pivot, landmarks touched one by one, the functional movement, then the exam.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/io/marker_set.h"
#include "core/io/trc.h"
#include "core/joints/catalogue.h"
#include "core/sim/anatomical_subject.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct ExamConfig {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  CarrierDefinition proximal = defaultProximalCarrier();
  CarrierDefinition distal = defaultDistalCarrier();
  double rate_hz = 60.0;
  double noise_rms3d_mm = 0.25;       // white noise per marker, 3D RMS (MarkerNoiseSpec)
  double speed_deg_s = 60.0;          // joint speed during a move
  double neutral_hold_s = 2.0;        // still at the start (the neutral window)
  double phantom_probability = 0.02;  // chance per frame of one phantom reflection
  bool occlusion = true;              // hide one distal marker for 0.6 s mid-exam
  std::uint32_t seed = 1;
  // Each carrier is strapped on turned off its segment's anatomical axes by an angle drawn
  // uniformly in 0.5–1.5 × misalign_deg about a random axis. Drawn from misalign_seed alone, so
  // every round of a repeating exam (whose rounds change `seed`) and examStaticTrial see the
  // carriers sit the same way. 0: carrier frame = anatomical frame, as before.
  double misalign_deg = 0;
  std::uint32_t misalign_seed = 1;
  // How far the subject moves in each direction, as a fraction of the normal range
  // (docs/clinical-rom.md): 0.9 a healthy joint, less an injured one (a stiff elbow: 0.5).
  double reach_fraction = 0.9;
  // A pointer in view (a third carrier, kPointerCarrier): its tip (pointer_tip_mm, in the
  // definition's coordinates) rests in a divot at pointer_divot_mm (tracker coordinates) while
  // the examiner rotates it about two axes, ±pointer_swing_deg, throughout the exam.
  std::optional<CarrierDefinition> pointer;
  Eigen::Vector3d pointer_tip_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d pointer_divot_mm{-180, -60, -1350};
  double pointer_swing_deg = 25.0;
  // A calibration session before the exam (CalibrationSchedule below): the pivot, then the tip
  // held on every landmark of calibrationLandmarks(joint, side) in that order while the subject
  // stands at the anatomical zero, then the joint's functional movement, then the exam. Without
  // a pointer the examiner uses defaultPointer() with its tip at the origin.
  bool calibration_session = false;
  double session_pivot_s = 6.0;     // the pointer pivots in its divot
  double landmark_hold_s = 1.5;     // the tip still on the skin over each landmark
  double landmark_move_s = 0.8;     // the move between two landmarks, the tip lifted …
  double landmark_lift_mm = 40.0;   // … this far off the skin half way
  double landmark_error_mm = 2.0;   // each landmark touched this far off (palpation), seeded
  std::uint32_t landmark_seed = 1;  // draws the directions of those errors
  static CarrierDefinition defaultProximalCarrier();
  static CarrierDefinition defaultDistalCarrier();
  // A 5-marker stylus: tip at the origin, its markers 50–140 mm up the +z axis, 120 mm wide.
  static CarrierDefinition defaultPointer();
};

// Index of a carrier in SimFrame's per-carrier arrays.
inline constexpr int kProximalCarrier = 0;
inline constexpr int kDistalCarrier = 1;
inline constexpr int kPointerCarrier = 2;  // only with ExamConfig::pointer (else count 0)
inline constexpr int kSimCarriers = 3;

// What the examiner is doing (the calibration session's phases, then the exam).
enum class SessionPhase : std::uint8_t { Pivot, Landmarks, Functional, Exam };
const char* sessionPhaseName(SessionPhase phase);  // "pivot", "landmarks", "functional", "exam"

// A stretch of the simulator's clock (SimFrame::time_s), s.
struct SessionSpan {
  double start_s = 0, duration_s = 0;
  double end_s() const { return start_s + duration_s; }
  bool contains(double t) const { return t >= start_s && t < end_s(); }
};

// The calibration session's timetable (ExamConfig::calibration_session), so that the visualiser
// and the tests can follow it: pivot → landmarks → functional → exam, back to back from t = 0.
// Landmarks: for each key of calibrationLandmarks(joint, side), in that order, a move of
// landmark_move_s (from the divot for the first; the tip lifted off the skin) then a hold of
// landmark_hold_s with the tip still on the skin; after the last hold the pointer goes back to
// its divot (one more move) and pivots there for the rest of the session. The subject stands at
// the anatomical zero (swaying slightly, as in examStaticTrial) until the functional movement:
// hip, shoulder: circles ±45° about the ISB flexion (Z) and ab/adduction (X) axes for 20 s;
// knee, elbow: flexion 0 → 90° → 0 three times in 15 s; other joints: none (duration 0).
// Without a calibration session every span but the exam is empty and the exam starts at 0.
struct LandmarkHold {
  std::string key;   // "LE_R"
  SessionSpan move;  // onto the landmark
  SessionSpan hold;  // the tip still on it
};
struct CalibrationSchedule {
  bool enabled = false;
  SessionSpan pivot, landmarks, functional, exam;
  std::optional<Joint> functional_joint;  // the movement's joint (SCoRE / SARA), when there is one
  std::vector<LandmarkHold> holds;        // calibrationLandmarks order
  SessionPhase phaseAt(double t) const;
  int holdAt(double t) const;  // index into holds of the hold under way at t, −1 when none
  double duration_s() const { return exam.end_s(); }
};

struct SimFrame {
  long frame = 0;
  double time_s = 0;
  std::array<Eigen::Vector3d, kMaxStrays> strays{};
  int stray_count = 0;
  // The same markers labeled, per carrier (kProximalCarrier, kDistalCarrier), in definition
  // order: the noisy positions the strays were shuffled from (an occluded marker is not visible
  // and keeps its noise-free position; phantoms are not in here). carrier_count[c] is the number
  // of markers of carrier c written (its definition, at most kMaxCarrierMarkers).
  std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, kSimCarriers> carrier_markers{};
  std::array<std::array<bool, kMaxCarrierMarkers>, kSimCarriers> carrier_visible{};
  std::array<int, kSimCarriers> carrier_count{};
  // Noise-free pose of each carrier: marker_i(tracker) = R·markers_mm[i] + t, i.e. the rigid
  // transform from the carrier definition's coordinates to tracker coordinates (mm).
  std::array<Eigen::Matrix3d, kSimCarriers> carrier_rotation{
      Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<Eigen::Vector3d, kSimCarriers> carrier_translation{
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // joint rotation between the anatomical frames (docs/architecture.md §5.4), whatever the
  // carriers' mounting
  Eigen::Matrix3d truth_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d truth_clinical_deg = Eigen::Vector3d::Zero();  // of the joint's ISB preset
  // The pointer (carrier kPointerCarrier, its labeled markers above): its true tip in tracker
  // coordinates (zero without a pointer), the session's phase, and during a landmark hold which
  // landmark is touched (index into CalibrationSchedule::holds, else −1) and where that landmark
  // truly is (the tip sits landmark_error_mm off it).
  Eigen::Vector3d truth_tip_mm = Eigen::Vector3d::Zero();
  SessionPhase phase = SessionPhase::Exam;
  int touching = -1;
  Eigen::Vector3d truth_landmark_mm = Eigen::Vector3d::Zero();
};

class ExamSimulator {
 public:
  explicit ExamSimulator(ExamConfig config);
  double duration_s() const { return duration_s_; }
  long frameCount() const;
  // Fills the next frame; false after the end of the exam.
  bool next(SimFrame* frame);
  const ExamConfig& config() const { return config_; }
  // A carrier's mounting: its frame's axes in its segment's anatomical frame (identity when
  // misalign_deg is 0), and the angle between the two.
  const Eigen::Matrix3d& mounting(int carrier) const;
  double misalignmentDeg(int carrier) const;
  // The session's timetable (exam only, from 0, without ExamConfig::calibration_session).
  const CalibrationSchedule& schedule() const { return schedule_; }

  // The noise-free subject at exam time t with joint rotation R: the carriers' markers in
  // definition order, their poses, and every skeleton landmark (tracker coordinates).
  struct Placement {
    std::array<std::vector<Eigen::Vector3d>, kSimCarriers> markers;
    std::array<Eigen::Matrix3d, kSimCarriers> rotation;
    std::array<Eigen::Vector3d, kSimCarriers> translation;
    std::vector<std::pair<std::string, Eigen::Vector3d>> landmarks;  // at R = identity only
  };
  // t is the simulator's clock: in a calibration session the pointer is where the schedule has
  // it, and the sway is the static trial's small one until the functional movement.
  Placement place(double t, const Eigen::Matrix3d& R, bool sway = true) const;

 private:
  struct PointerPose {
    Eigen::Matrix3d R;
    Eigen::Vector3d tip;
  };
  struct Body {  // the proximal segment's anatomical axes and the skeleton's origin at time t
    Eigen::Matrix3d Wp;
    Eigen::Vector3d origin;
  };
  Body bodyAt(double t, double sway_deg) const;
  double swayDegAt(double t) const;
  Eigen::Matrix3d pivotRotation(double t) const;
  Eigen::Matrix3d touchRotation(std::size_t hold) const;
  Eigen::Vector3d touchTarget(std::size_t hold, const Body& body) const;
  PointerPose pointerAt(double t, const Body& body) const;
  Eigen::Matrix3d functionalRotationAt(double t) const;  // t from the movement's start
  Eigen::Matrix3d composeAxes(const Eigen::Vector3d& axis_rad) const;  // ISB Z·X·Y, mirrored
  struct Phase {
    int axis;                 // ISB axis moved (0 X, 1 Y, 2 Z), −1 = hold
    double from_deg, to_deg;  // clinical value (positive = the preset's positive motion)
    double duration_s;
  };
  Eigen::Matrix3d jointRotationAt(double t) const;

  ExamConfig config_;
  std::array<Eigen::Matrix3d, 2> mounting_;
  JointPreset isb_, paper_;
  std::vector<Phase> phases_;
  double duration_s_ = 0;
  CalibrationSchedule schedule_;
  // per hold: the landmark in the proximal anatomical frame at zero and the palpation error
  std::vector<Eigen::Vector3d> touch_landmark_, touch_error_;
  JointSkeleton skeleton_;
  long index_ = 0;
  std::mt19937 rng_;
};

// A static calibration trial of the emulator's subject: joints at the anatomical zero, standing
// nearly still, the carriers as worn in the exam and a skin marker on every skeleton landmark
// (and on the joint centres, standing in for their regression or functional estimate). Each
// landmark marker sits off the true landmark by a fixed error, isotropic Gaussian of 3D RMS
// skin_error_mm (palpation), plus the exam's tracker noise per frame. The marker set names the
// carriers "proximal" and "distal" with their segments, sides, labels and layouts.
struct ExamStaticTrial {
  MarkerSet marker_set;
  TrcData trial;
};
ExamStaticTrial examStaticTrial(const ExamConfig& config, double seconds = 3.0,
                                double skin_error_mm = 2.0);

}  // namespace romscope
