#pragma once
// A simulated subject performing a ROM exam of one joint, seen by a Polaris as unlabeled strays.
//
// The script: hold neutral, then for flexion, ab/adduction and axial rotation in turn (those with a
// clinical norm) move to 90 % of the normal range in the positive direction and back, then the
// negative direction and back, with short holds. The proximal segment sways a few degrees (the
// two-carrier mode removes it). Markers get white noise, the order is shuffled, one distal marker
// is occluded for a while, and phantom reflections appear now and then. Ground truth travels with
// every frame.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/joints/catalogue.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct ExamConfig {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  CarrierDefinition proximal = defaultProximalCarrier();
  CarrierDefinition distal = defaultDistalCarrier();
  double rate_hz = 60.0;
  double noise_rms3d_mm = 0.25;       // white noise per marker, 3D RMS
  double speed_deg_s = 60.0;          // joint speed during a move
  double neutral_hold_s = 2.0;        // still at the start (the neutral window)
  double phantom_probability = 0.02;  // chance per frame of one phantom reflection
  bool occlusion = true;              // hide one distal marker for 0.6 s mid-exam
  std::uint32_t seed = 1;
  static CarrierDefinition defaultProximalCarrier();
  static CarrierDefinition defaultDistalCarrier();
};

// Index of a carrier in SimFrame's per-carrier arrays.
inline constexpr int kProximalCarrier = 0;
inline constexpr int kDistalCarrier = 1;

struct SimFrame {
  long frame = 0;
  double time_s = 0;
  std::array<Eigen::Vector3d, kMaxStrays> strays{};
  int stray_count = 0;
  // The same markers labeled, per carrier (kProximalCarrier, kDistalCarrier), in definition
  // order: the noisy positions the strays were shuffled from (an occluded marker is not visible
  // and keeps its noise-free position; phantoms are not in here). carrier_count[c] is the number
  // of markers of carrier c written (its definition, at most kMaxCarrierMarkers).
  std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, 2> carrier_markers{};
  std::array<std::array<bool, kMaxCarrierMarkers>, 2> carrier_visible{};
  std::array<int, 2> carrier_count{};
  // Noise-free pose of each carrier: marker_i(tracker) = R·markers_mm[i] + t, i.e. the rigid
  // transform from the carrier definition's coordinates to tracker coordinates (mm).
  std::array<Eigen::Matrix3d, 2> carrier_rotation{Eigen::Matrix3d::Identity(),
                                                  Eigen::Matrix3d::Identity()};
  std::array<Eigen::Vector3d, 2> carrier_translation{Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d::Zero()};
  Eigen::Matrix3d truth_rotation = Eigen::Matrix3d::Identity();  // joint rotation (design.md)
  Eigen::Vector3d truth_clinical_deg = Eigen::Vector3d::Zero();  // of the joint's ISB preset
};

class ExamSimulator {
 public:
  explicit ExamSimulator(ExamConfig config);
  double duration_s() const { return duration_s_; }
  long frameCount() const;
  // Fills the next frame; false after the end of the exam.
  bool next(SimFrame* frame);
  const ExamConfig& config() const { return config_; }

 private:
  struct Phase {
    int axis;                 // ISB axis moved (0 X, 1 Y, 2 Z), −1 = hold
    double from_deg, to_deg;  // clinical value (positive = the preset's positive motion)
    double duration_s;
  };
  Eigen::Matrix3d jointRotationAt(double t) const;

  ExamConfig config_;
  JointPreset isb_, paper_;
  std::vector<Phase> phases_;
  double duration_s_ = 0;
  long index_ = 0;
  std::mt19937 rng_;
};

}  // namespace romscope
