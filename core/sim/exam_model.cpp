#include "core/sim/exam_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"

namespace romscope {
namespace {

// Paper-mode (Z-Y-X) angle index of each ISB axis: Z → 0, Y → 1, X → 2.
int paperIndex(int axis) {
  return axis == 2 ? 0 : axis == 1 ? 1 : 2;
}

double smoothstep(double u) {
  return 0.5 - 0.5 * std::cos(kPi * std::clamp(u, 0.0, 1.0));
}

// Carrier markers in world space: the carrier frame (from its first three markers) equals the
// segment frame W; marker 1 sits at origin. *R, *t: the definition → world transform.
void placeCarrier(const CarrierDefinition& def, const Eigen::Matrix3d& W,
                  const Eigen::Vector3d& origin, std::vector<Eigen::Vector3d>* out,
                  Eigen::Matrix3d* R, Eigen::Vector3d* t) {
  const Eigen::Matrix3d F = *carrierFrame(def.markers_mm);
  const Eigen::Matrix3d M = W * F.transpose();
  for (const auto& m : def.markers_mm) out->push_back(M * (m - def.markers_mm[0]) + origin);
  *R = M;
  *t = origin - M * def.markers_mm[0];
}

}  // namespace

CarrierDefinition ExamConfig::defaultProximalCarrier() {
  // asymmetric 4-marker layout (NDI 8700339 style), mm
  return {"proximal", {{0, 0, 0}, {0, 28.59, 41.02}, {0, 0, 88.0}, {0, -44.32, 40.45}}};
}

CarrierDefinition ExamConfig::defaultDistalCarrier() {
  // a second, distinguishable asymmetric layout (NDI 8700340 style), mm
  return {"distal", {{0, 0, 0}, {0, 0, 50.0}, {0, 25.0, 100.0}, {0, -25.0, 135.0}}};
}

ExamSimulator::ExamSimulator(ExamConfig config)
    : config_(std::move(config)),
      isb_(jointPreset(config_.joint, config_.side, AngleMode::Isb)),
      paper_(jointPreset(config_.joint, config_.side, AngleMode::Paper)),
      rng_(config_.seed) {
  phases_.push_back({-1, 0, 0, config_.neutral_hold_s});
  for (int axis : {2, 0, 1}) {  // flexion, ab/adduction, axial rotation
    const ClinicalAngle& a = paper_.angles[static_cast<std::size_t>(paperIndex(axis))];
    for (double target : {0.9 * a.normal.positive_deg, -0.9 * a.normal.negative_deg}) {
      if (std::abs(target) < 1.0) continue;
      const double move = std::abs(target) / config_.speed_deg_s;
      phases_.push_back({axis, 0, target, move});
      phases_.push_back({axis, target, target, 0.5});
      phases_.push_back({axis, target, 0, move});
    }
    phases_.push_back({-1, 0, 0, 0.5});
  }
  for (const auto& p : phases_) duration_s_ += p.duration_s;
}

long ExamSimulator::frameCount() const {
  return static_cast<long>(std::floor(duration_s_ * config_.rate_hz)) + 1;
}

Eigen::Matrix3d ExamSimulator::jointRotationAt(double t) const {
  Eigen::Vector3d axis_value = Eigen::Vector3d::Zero();  // signed rotation about ISB X, Y, Z
  double start = 0;
  for (const auto& p : phases_) {
    if (t <= start + p.duration_s || &p == &phases_.back()) {
      if (p.axis >= 0) {
        const double u = p.duration_s > 0 ? (t - start) / p.duration_s : 1.0;
        const double clinical = p.from_deg + (p.to_deg - p.from_deg) * smoothstep(u);
        const ClinicalAngle& a = paper_.angles[static_cast<std::size_t>(paperIndex(p.axis))];
        const double sign = a.coefficient[static_cast<std::size_t>(paperIndex(p.axis))];
        axis_value[p.axis] = sign * clinical * kRadPerDeg;
      }
      break;
    }
    start += p.duration_s;
  }
  const Eigen::Matrix3d R = axisRotation(2, axis_value.z()) * axisRotation(0, axis_value.x()) *
                            axisRotation(1, axis_value.y());
  if (config_.side == Side::Left && isb_.mirror) {
    const Eigen::Matrix3d M = Eigen::Vector3d(1, 1, -1).asDiagonal();
    return M * R * M;  // the same clinical motion on the mirrored limb
  }
  return R;
}

bool ExamSimulator::next(SimFrame* out) {
  if (index_ >= frameCount()) return false;
  const double t = static_cast<double>(index_) / config_.rate_hz;
  out->frame = index_ + 1;
  out->time_s = t;
  const Eigen::Matrix3d R = jointRotationAt(t);
  out->truth_rotation = R;
  out->truth_clinical_deg =
      clinicalAngles(isb_, decomposeEuler(presetRotation(isb_, R), isb_.sequence).deg());

  // the subject faces the camera 1.5 m away (tracker z toward the subject is −z); ISB X
  // anterior → tracker +z, Y superior → tracker +y, Z right → tracker −x… with a slight turn
  Eigen::Matrix3d body;
  body.col(0) = Eigen::Vector3d(0, 0, 1);
  body.col(1) = Eigen::Vector3d(0, 1, 0);
  body.col(2) = Eigen::Vector3d(-1, 0, 0);
  body = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()) * body;
  const double sway = 3.0 * kRadPerDeg * std::sin(2 * kPi * 0.3 * t);
  const Eigen::Matrix3d Wp = body * axisRotation(2, sway) * axisRotation(0, 0.5 * sway);
  const Eigen::Matrix3d Wd = Wp * R;
  const Eigen::Vector3d joint_centre(40, -100, -1500);
  std::vector<Eigen::Vector3d> markers;
  placeCarrier(config_.proximal, Wp, joint_centre + Wp * Eigen::Vector3d(30, 150, 60), &markers,
               &out->carrier_rotation[kProximalCarrier],
               &out->carrier_translation[kProximalCarrier]);
  const std::size_t proximal_count = markers.size();
  placeCarrier(config_.distal, Wd, joint_centre + Wd * Eigen::Vector3d(30, -160, 60), &markers,
               &out->carrier_rotation[kDistalCarrier], &out->carrier_translation[kDistalCarrier]);
  // marker i of `markers` → (carrier, index in its definition)
  const auto labelOf = [&](std::size_t i) {
    return i < proximal_count ? std::pair<int, std::size_t>{kProximalCarrier, i}
                              : std::pair<int, std::size_t>{kDistalCarrier, i - proximal_count};
  };
  for (int c = 0; c < 2; ++c) {
    const std::size_t n = c == kProximalCarrier ? proximal_count : markers.size() - proximal_count;
    out->carrier_count[static_cast<std::size_t>(c)] =
        static_cast<int>(std::min<std::size_t>(n, kMaxCarrierMarkers));
    out->carrier_visible[static_cast<std::size_t>(c)].fill(false);
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const auto [c, k] = labelOf(i);
    if (k < kMaxCarrierMarkers) out->carrier_markers[static_cast<std::size_t>(c)][k] = markers[i];
  }

  std::normal_distribution<double> noise(0, config_.noise_rms3d_mm / std::sqrt(3.0));
  std::vector<Eigen::Vector3d> strays;
  const bool occluded = config_.occlusion && std::abs(t - 0.45 * duration_s_) < 0.3;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (occluded && i == markers.size() - 1) continue;  // last distal marker hidden
    strays.push_back(markers[i] + Eigen::Vector3d(noise(rng_), noise(rng_), noise(rng_)));
    const auto [c, k] = labelOf(i);
    if (k < kMaxCarrierMarkers) {
      out->carrier_markers[static_cast<std::size_t>(c)][k] = strays.back();
      out->carrier_visible[static_cast<std::size_t>(c)][k] = true;
    }
  }
  std::uniform_real_distribution<double> u01(0, 1);
  if (u01(rng_) < config_.phantom_probability) {
    std::uniform_real_distribution<double> around(-150, 150);
    strays.push_back(markers[proximal_count] +
                     Eigen::Vector3d(around(rng_), around(rng_), around(rng_)));
  }
  std::shuffle(strays.begin(), strays.end(), rng_);
  out->stray_count = static_cast<int>(std::min<std::size_t>(strays.size(), kMaxStrays));
  for (int i = 0; i < out->stray_count; ++i)
    out->strays[static_cast<std::size_t>(i)] = strays[static_cast<std::size_t>(i)];
  ++index_;
  return true;
}

}  // namespace romscope
