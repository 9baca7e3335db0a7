#include "core/sim/exam_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/live_calibration.h"
#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/sim/anatomical_subject.h"
#include "core/tracking/marker_noise.h"

namespace romscope {
namespace {

// Paper-mode (Z-Y-X) angle index of each ISB axis: Z → 0, Y → 1, X → 2.
int paperIndex(int axis) {
  return axis == 2 ? 0 : axis == 1 ? 1 : 2;
}

double smoothstep(double u) {
  return 0.5 - 0.5 * std::cos(kPi * std::clamp(u, 0.0, 1.0));
}

// Carrier markers in world space: the carrier frame (from its first three markers) equals W (the
// segment frame turned by the carrier's mounting); marker 1 sits at origin. *R, *t: the
// definition → world transform.
void placeCarrier(const CarrierDefinition& def, const Eigen::Matrix3d& W,
                  const Eigen::Vector3d& origin, std::vector<Eigen::Vector3d>* out,
                  Eigen::Matrix3d* R, Eigen::Vector3d* t) {
  const Eigen::Matrix3d F = *carrierFrame(def.markers_mm);
  const Eigen::Matrix3d M = W * F.transpose();
  for (const auto& m : def.markers_mm) out->push_back(M * (m - def.markers_mm[0]) + origin);
  *R = M;
  *t = origin - M * def.markers_mm[0];
}

// The subject faces the camera 1.5 m away (tracker z toward the subject is −z); ISB X anterior →
// tracker +z, Y superior → tracker +y, Z right → tracker −x… with a slight turn.
Eigen::Matrix3d bodyAxes() {
  Eigen::Matrix3d body;
  body.col(0) = Eigen::Vector3d(0, 0, 1);
  body.col(1) = Eigen::Vector3d(0, 1, 0);
  body.col(2) = Eigen::Vector3d(-1, 0, 0);
  return Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()) * body;
}

const Eigen::Vector3d kJointCentre(40, -100, -1500);

// A pointer orientation whose long axis (+z of the definition, toward its markers) points along
// `up` (tracker), its x axis horizontal.
Eigen::Matrix3d pointerAxes(const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = up.normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  Eigen::Matrix3d m;
  m << x, z.cross(x), z;
  return m;
}

constexpr double kStaticSwayDeg = 0.15;  // standing still (static trial, calibration)
constexpr double kExamSwayDeg = 3.0;     // the proximal segment during the exam

}  // namespace

const char* sessionPhaseName(SessionPhase phase) {
  switch (phase) {
    case SessionPhase::Pivot:
      return "pivot";
    case SessionPhase::Landmarks:
      return "landmarks";
    case SessionPhase::Functional:
      return "functional";
    case SessionPhase::Exam:
      return "exam";
  }
  return "exam";
}

SessionPhase CalibrationSchedule::phaseAt(double t) const {
  if (!enabled || t >= functional.end_s()) return SessionPhase::Exam;
  if (t < pivot.end_s()) return SessionPhase::Pivot;
  if (t < landmarks.end_s()) return SessionPhase::Landmarks;
  return SessionPhase::Functional;
}

int CalibrationSchedule::holdAt(double t) const {
  for (std::size_t i = 0; i < holds.size(); ++i)
    if (holds[i].hold.contains(t)) return static_cast<int>(i);
  return -1;
}

CarrierDefinition ExamConfig::defaultPointer() {
  // a wide array close to the tip: with 0.25 mm marker noise the tip's error (Fitzpatrick 1998,
  // docs/anatomical-frames.md §5.2) is ≈ 0.22 mm RMS; a slim 4-marker wand 90–175 mm up gives 0.45
  return {"pointer", {{-45, 0, 50}, {0, 65, 80}, {0, -55, 95}, {50, 0, 115}, {0, 10, 140}}};
}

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
  std::mt19937 mount_rng(config_.misalign_seed);
  for (auto& m : mounting_) {
    m.setIdentity();
    if (config_.misalign_deg <= 0) continue;
    std::normal_distribution<double> n(0, 1);
    Eigen::Vector3d axis(n(mount_rng), n(mount_rng), n(mount_rng));
    axis.normalize();
    std::uniform_real_distribution<double> u(0.5 * config_.misalign_deg,
                                             1.5 * config_.misalign_deg);
    m = expSO3(axis * u(mount_rng) * kRadPerDeg);
  }
  phases_.push_back({-1, 0, 0, config_.neutral_hold_s});
  for (int axis : {2, 0, 1}) {  // flexion, ab/adduction, axial rotation
    const ClinicalAngle& a = paper_.angles[static_cast<std::size_t>(paperIndex(axis))];
    for (double target : {config_.reach_fraction * a.normal.positive_deg,
                          -config_.reach_fraction * a.normal.negative_deg}) {
      if (std::abs(target) < 1.0) continue;
      const double move = std::abs(target) / config_.speed_deg_s;
      phases_.push_back({axis, 0, target, move});
      phases_.push_back({axis, target, target, 0.5});
      phases_.push_back({axis, target, 0, move});
    }
    phases_.push_back({-1, 0, 0, 0.5});
  }
  double exam_s = 0;
  for (const auto& p : phases_) exam_s += p.duration_s;
  skeleton_ = jointSkeleton(config_.joint, config_.side);
  schedule_.exam = {0, exam_s};
  if (config_.calibration_session) {
    if (!config_.pointer) {
      config_.pointer = ExamConfig::defaultPointer();
      config_.pointer_tip_mm.setZero();
    }
    schedule_.enabled = true;
    schedule_.pivot = {0, std::max(0.0, config_.session_pivot_s)};
    double t = schedule_.pivot.end_s();
    const double move = std::max(1.0 / config_.rate_hz, config_.landmark_move_s);
    const double hold = std::max(0.0, config_.landmark_hold_s);
    std::mt19937 rng(config_.landmark_seed * 2246822519u + 3u);
    std::normal_distribution<double> n(0, 1);
    for (const std::string& key : calibrationLandmarks(config_.joint, config_.side)) {
      const auto it = skeleton_.landmarks.find(key);
      if (it == skeleton_.landmarks.end()) continue;  // not on this skeleton
      LandmarkHold h{key, {t, move}, {t + move, hold}};
      t = h.hold.end_s();
      schedule_.holds.push_back(std::move(h));
      touch_landmark_.push_back(it->second);
      Eigen::Vector3d d(n(rng), n(rng), n(rng));
      touch_error_.push_back(d.normalized() * config_.landmark_error_mm);
    }
    if (!schedule_.holds.empty()) t += move;  // back to the divot
    schedule_.landmarks = {schedule_.pivot.end_s(), t - schedule_.pivot.end_s()};
    double functional_s = 0;
    if (config_.joint == Joint::Hip || config_.joint == Joint::Shoulder) functional_s = 20.0;
    if (config_.joint == Joint::Knee || config_.joint == Joint::Elbow) functional_s = 15.0;
    if (functional_s > 0) schedule_.functional_joint = config_.joint;
    schedule_.functional = {t, functional_s};
    schedule_.exam = {schedule_.functional.end_s(), exam_s};
  } else {
    schedule_.pivot = schedule_.landmarks = schedule_.functional = {0, 0};
  }
  duration_s_ = schedule_.exam.end_s();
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
  return composeAxes(axis_value);
}

Eigen::Matrix3d ExamSimulator::composeAxes(const Eigen::Vector3d& axis_value) const {
  const Eigen::Matrix3d R = axisRotation(2, axis_value.z()) * axisRotation(0, axis_value.x()) *
                            axisRotation(1, axis_value.y());
  if (config_.side == Side::Left && isb_.mirror) {
    const Eigen::Matrix3d M = Eigen::Vector3d(1, 1, -1).asDiagonal();
    return M * R * M;  // the same clinical motion on the mirrored limb
  }
  return R;
}

Eigen::Matrix3d ExamSimulator::functionalRotationAt(double t) const {
  Eigen::Vector3d axis_value = Eigen::Vector3d::Zero();
  const double d = schedule_.functional.duration_s;
  if (config_.joint == Joint::Hip || config_.joint == Joint::Shoulder) {
    // circles: flexion/extension and ab/adduction ±45°, 5 s a turn, eased in and out
    const double envelope = smoothstep(t / 1.5) * smoothstep((d - t) / 1.5);
    const double w = 2 * kPi * t / 5.0;
    axis_value.z() = 45.0 * kRadPerDeg * envelope * std::sin(w);
    axis_value.x() = 45.0 * kRadPerDeg * envelope * std::cos(w);
  } else if (config_.joint == Joint::Knee || config_.joint == Joint::Elbow) {
    // flexion 0 → 90° → 0, three times
    const ClinicalAngle& a = paper_.angles[static_cast<std::size_t>(paperIndex(2))];
    const double sign = a.coefficient[static_cast<std::size_t>(paperIndex(2))];
    const double u = d > 0 ? std::fmod(t, d / 3.0) / (d / 3.0) : 0.0;
    axis_value.z() = sign * 90.0 * kRadPerDeg * (0.5 - 0.5 * std::cos(2 * kPi * u));
  }
  return composeAxes(axis_value);
}

double ExamSimulator::swayDegAt(double t) const {
  if (!schedule_.enabled) return kExamSwayDeg;
  // standing still for the pivot and the landmarks; the exam's sway grows in over 1 s
  return kStaticSwayDeg +
         (kExamSwayDeg - kStaticSwayDeg) * smoothstep((t - schedule_.functional.start_s) / 1.0);
}

ExamSimulator::Body ExamSimulator::bodyAt(double t, double sway_deg) const {
  const double sway = sway_deg * kRadPerDeg * std::sin(2 * kPi * 0.3 * t);
  Body b;
  b.Wp = bodyAxes() * axisRotation(2, sway) * axisRotation(0, 0.5 * sway);
  b.origin = kJointCentre - b.Wp * skeleton_.centre_mm;
  return b;
}

// In the divot: the long axis up and toward the camera, swung about its x and y axes.
Eigen::Matrix3d ExamSimulator::pivotRotation(double t) const {
  const double a = config_.pointer_swing_deg * kRadPerDeg;
  return pointerAxes(Eigen::Vector3d(0.25, 0.5, 1.0)) *
         expSO3(Eigen::Vector3d(a * std::sin(2 * kPi * 0.23 * t),
                                a * std::sin(2 * kPi * 0.37 * t + 1.0), 0));
}

// On a landmark: the long axis toward the camera, a little tilted, differently for each.
Eigen::Matrix3d ExamSimulator::touchRotation(std::size_t hold) const {
  const double i = static_cast<double>(hold);
  return pointerAxes(Eigen::Vector3d(0.15, 0.2, 1.0)) *
         expSO3(Eigen::Vector3d(0.12 * std::sin(1.7 * i), 0.12 * std::cos(2.3 * i), 0));
}

Eigen::Vector3d ExamSimulator::touchTarget(std::size_t hold, const Body& body) const {
  return body.Wp * (touch_landmark_[hold] + touch_error_[hold]) + body.origin;
}

ExamSimulator::PointerPose ExamSimulator::pointerAt(double t, const Body& body) const {
  const PointerPose divot{pivotRotation(t), config_.pointer_divot_mm};
  if (!schedule_.enabled || schedule_.holds.empty() || !schedule_.landmarks.contains(t))
    return divot;
  const auto touch = [&](std::size_t i) {
    return PointerPose{touchRotation(i), touchTarget(i, body)};
  };
  // between two poses: the tip lifted off the skin along the pointer's axis half way
  const auto between = [&](const PointerPose& a, const PointerPose& b, const SessionSpan& move) {
    const double u = std::clamp((t - move.start_s) / move.duration_s, 0.0, 1.0);
    const double s = smoothstep(u);
    const Eigen::Matrix3d R = a.R * expSO3(s * logSO3(a.R.transpose() * b.R));
    return PointerPose{
        R, a.tip + s * (b.tip - a.tip) + config_.landmark_lift_mm * std::sin(kPi * u) * R.col(2)};
  };
  for (std::size_t i = 0; i < schedule_.holds.size(); ++i) {
    const LandmarkHold& h = schedule_.holds[i];
    if (t < h.move.start_s) break;
    if (h.hold.contains(t)) return touch(i);
    if (h.move.contains(t)) {
      const PointerPose from =
          i == 0 ? PointerPose{pivotRotation(h.move.start_s), config_.pointer_divot_mm}
                 : touch(i - 1);
      return between(from, touch(i), h.move);
    }
  }
  const std::size_t last = schedule_.holds.size() - 1;
  const double back = schedule_.holds[last].hold.end_s();
  return between(touch(last),
                 PointerPose{pivotRotation(schedule_.landmarks.end_s()), config_.pointer_divot_mm},
                 SessionSpan{back, schedule_.landmarks.end_s() - back});
}

bool ExamSimulator::next(SimFrame* out) {
  if (index_ >= frameCount()) return false;
  const double t = static_cast<double>(index_) / config_.rate_hz;
  out->frame = index_ + 1;
  out->time_s = t;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // standing at the anatomical zero
  if (!schedule_.enabled)
    R = jointRotationAt(t);
  else if (t >= schedule_.exam.start_s)
    R = jointRotationAt(t - schedule_.exam.start_s);
  else if (t >= schedule_.functional.start_s)
    R = functionalRotationAt(t - schedule_.functional.start_s);
  out->phase = schedule_.phaseAt(t);
  out->truth_rotation = R;
  out->truth_clinical_deg =
      clinicalAngles(isb_, decomposeEuler(presetRotation(isb_, R), isb_.sequence).deg());

  const Placement pl = place(t, R);
  out->touching = schedule_.holdAt(t);
  out->truth_landmark_mm.setZero();
  if (out->touching >= 0) {
    const Body body = bodyAt(t, swayDegAt(t));
    out->truth_landmark_mm =
        body.Wp * touch_landmark_[static_cast<std::size_t>(out->touching)] + body.origin;
  }
  out->truth_tip_mm.setZero();
  if (config_.pointer)
    out->truth_tip_mm =
        pl.rotation[kPointerCarrier] * config_.pointer_tip_mm + pl.translation[kPointerCarrier];
  std::vector<Eigen::Vector3d> markers;
  std::array<std::size_t, kSimCarriers> offset{};
  for (std::size_t c = 0; c < static_cast<std::size_t>(kSimCarriers); ++c) {
    offset[c] = markers.size();
    markers.insert(markers.end(), pl.markers[c].begin(), pl.markers[c].end());
    out->carrier_rotation[c] = pl.rotation[c];
    out->carrier_translation[c] = pl.translation[c];
    out->carrier_count[c] =
        static_cast<int>(std::min<std::size_t>(pl.markers[c].size(), kMaxCarrierMarkers));
    out->carrier_visible[c].fill(false);
  }
  const std::size_t proximal_count = pl.markers[kProximalCarrier].size();
  // marker i of `markers` → (carrier, index in its definition)
  const auto labelOf = [&](std::size_t i) {
    int c = kSimCarriers - 1;
    while (c > 0 && i < offset[static_cast<std::size_t>(c)]) --c;
    return std::pair<int, std::size_t>{c, i - offset[static_cast<std::size_t>(c)]};
  };
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const auto [c, k] = labelOf(i);
    if (k < kMaxCarrierMarkers) out->carrier_markers[static_cast<std::size_t>(c)][k] = markers[i];
  }
  const std::size_t last_distal = offset[kDistalCarrier] + pl.markers[kDistalCarrier].size() - 1;

  std::normal_distribution<double> noise(0, MarkerNoiseSpec{config_.noise_rms3d_mm}.perAxisSdMm());
  std::vector<Eigen::Vector3d> strays;
  const bool occluded =
      config_.occlusion &&
      std::abs(t - (schedule_.exam.start_s + 0.45 * schedule_.exam.duration_s)) < 0.3;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (occluded && i == last_distal) continue;  // last distal marker hidden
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

const Eigen::Matrix3d& ExamSimulator::mounting(int carrier) const {
  return mounting_[carrier == kProximalCarrier ? 0 : 1];
}

double ExamSimulator::misalignmentDeg(int carrier) const {
  return rotationAngleBetween(Eigen::Matrix3d::Identity(), mounting(carrier)) * kDegPerRad;
}

ExamSimulator::Placement ExamSimulator::place(double t, const Eigen::Matrix3d& R,
                                              bool sway_on) const {
  const Body body = bodyAt(t, sway_on ? swayDegAt(t) : kStaticSwayDeg);
  const Eigen::Matrix3d& Wp = body.Wp;
  const Eigen::Matrix3d Wd = Wp * R;
  Placement out;
  placeCarrier(config_.proximal, Wp * mounting_[0],
               kJointCentre + Wp * Eigen::Vector3d(30, 150, 60), &out.markers[kProximalCarrier],
               &out.rotation[kProximalCarrier], &out.translation[kProximalCarrier]);
  placeCarrier(config_.distal, Wd * mounting_[1], kJointCentre + Wd * Eigen::Vector3d(30, -160, 60),
               &out.markers[kDistalCarrier], &out.rotation[kDistalCarrier],
               &out.translation[kDistalCarrier]);
  out.rotation[kPointerCarrier].setIdentity();
  out.translation[kPointerCarrier].setZero();
  if (config_.pointer) {
    const PointerPose pp = pointerAt(t, body);
    out.rotation[kPointerCarrier] = pp.R;
    out.translation[kPointerCarrier] = pp.tip - pp.R * config_.pointer_tip_mm;
    for (const auto& m : config_.pointer->markers_mm)
      out.markers[kPointerCarrier].push_back(pp.R * m + out.translation[kPointerCarrier]);
  }
  if (!sway_on)  // the static pose: every landmark, all segments at the anatomical zero
    for (const auto& [key, p] : skeleton_.landmarks)
      out.landmarks.emplace_back(key, Wp * p + body.origin);
  return out;
}

ExamStaticTrial examStaticTrial(const ExamConfig& config, double seconds, double skin_error_mm) {
  ExamConfig c = config;
  c.pointer.reset();
  c.calibration_session = false;
  const ExamSimulator sim(c);
  ExamStaticTrial out;
  const auto [ps, ds] = jointSegments(c.joint);
  for (const auto& [def, seg] : {std::pair{&c.proximal, ps}, std::pair{&c.distal, ds}}) {
    MarkerSetCarrier m;
    m.def = *def;
    m.def.name = def == &c.proximal ? "proximal" : "distal";
    m.segment = seg;
    m.side = segmentSide(seg, c.side);
    for (std::size_t i = 0; i < def->markers_mm.size(); ++i)
      m.labels.push_back(m.def.name + "_" + std::to_string(i + 1));
    out.trial.labels.insert(out.trial.labels.end(), m.labels.begin(), m.labels.end());
    out.marker_set.carriers.push_back(m);
  }
  const ExamSimulator::Placement first = sim.place(0, Eigen::Matrix3d::Identity(), false);
  std::mt19937 rng(c.misalign_seed * 2654435761u + 17u);
  // skin_error_mm is a 3D RMS, as every marker-noise figure (MarkerNoiseSpec, the one model)
  std::normal_distribution<double> skin(0, MarkerNoiseSpec{skin_error_mm}.perAxisSdMm());
  std::vector<Eigen::Vector3d> skin_offset;
  for (const auto& [key, p] : first.landmarks) {
    out.marker_set.landmarks[key] = "LM." + key;
    out.trial.labels.push_back("LM." + key);
    skin_offset.emplace_back(skin(rng), skin(rng), skin(rng));
  }
  out.trial.data_rate_hz = out.trial.camera_rate_hz = c.rate_hz;
  std::normal_distribution<double> noise(0, MarkerNoiseSpec{c.noise_rms3d_mm}.perAxisSdMm());
  const auto frames = static_cast<long>(std::lround(seconds * c.rate_hz));
  for (long f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / c.rate_hz;
    const ExamSimulator::Placement pl = sim.place(t, Eigen::Matrix3d::Identity(), false);
    out.trial.frame_numbers.push_back(f + 1);
    out.trial.times_s.push_back(t);
    const auto add = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d x = p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      out.trial.coords_mm.insert(out.trial.coords_mm.end(), {x.x(), x.y(), x.z()});
    };
    for (int k = 0; k < 2; ++k)
      for (const auto& m : pl.markers[static_cast<std::size_t>(k)]) add(m);
    for (std::size_t i = 0; i < pl.landmarks.size(); ++i)
      add(pl.landmarks[i].second + skin_offset[i]);
  }
  return out;
}

}  // namespace romscope
