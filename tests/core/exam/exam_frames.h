#pragma once
// Frames for the exam tests: two carriers on a joint turned by a given rotation (exact), and the
// emulator's subject (core/sim) as labeled carrier observations.
#include <Eigen/Core>

#include "core/exam/exam_run.h"
#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/sim/exam_model.h"

namespace romscope::test {

inline const CarrierDefinition kDistal{"distal",
                                       {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}}};
inline const CarrierDefinition kProximal{"proximal",
                                         {{0, 0, 0}, {0, 70, 0}, {-40, 20, 30}, {30, 40, 10}}};

inline Eigen::Matrix3d about(int axis, double deg) {
  return axisRotation(axis, deg * kRadPerDeg);
}

// A carrier whose carrier frame is C with marker 1 at o.
inline CarrierObservation observe(const CarrierDefinition& def, const Eigen::Matrix3d& C,
                                  const Eigen::Vector3d& o) {
  const Eigen::Matrix3d W = C * carrierFrame(def.markers_mm)->transpose();
  CarrierObservation obs;
  obs.count = static_cast<int>(def.markers_mm.size());
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
    obs.position_mm[i] = W * (def.markers_mm[i] - def.markers_mm[0]) + o;
    obs.visible[i] = true;
  }
  return obs;
}

inline PipelineConfig twoCarrierConfig(Joint joint, Side side = Side::Right) {
  PipelineConfig c;
  c.preset = jointPreset(joint, side);
  c.distal = kDistal;
  c.proximal = kProximal;
  return c;
}

// The joint at rotation R (proximal carrier frame → distal carrier frame), the proximal carrier
// turned by `body` as the subject sways.
struct JointFrame {
  CarrierObservation distal, proximal;
};
inline JointFrame jointAt(const Eigen::Matrix3d& R,
                          const Eigen::Matrix3d& body = Eigen::Matrix3d::Identity()) {
  const Eigen::Matrix3d mount = about(0, 20) * about(1, -35);
  return {observe(kDistal, body * mount * R, {60, -40, -1400}),
          observe(kProximal, body * mount, {0, 0, -1500})};
}

// The emulator's frame as the two carriers' labeled observations.
inline JointFrame simFrame(const SimFrame& f) {
  JointFrame out;
  CarrierObservation* obs[2] = {&out.proximal, &out.distal};
  for (int c : {kProximalCarrier, kDistalCarrier}) {
    const auto cc = static_cast<std::size_t>(c);
    CarrierObservation& o = *obs[c];
    o.count = f.carrier_count[cc];
    for (std::size_t i = 0; i < static_cast<std::size_t>(o.count); ++i) {
      o.visible[i] = f.carrier_visible[cc][i];
      o.position_mm[i] = f.carrier_markers[cc][i];
    }
  }
  return out;
}

inline PipelineConfig simConfig(const ExamConfig& exam) {
  PipelineConfig c;
  c.preset = jointPreset(exam.joint, exam.side);
  c.distal = exam.distal;
  c.proximal = exam.proximal;
  return c;
}

}  // namespace romscope::test
