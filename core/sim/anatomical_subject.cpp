// A synthetic subject with misaligned carriers (see anatomical_subject.h).
#include "core/sim/anatomical_subject.h"

#include <cmath>
#include <random>

#include "core/calibration/calibration.h"
#include "core/geometry/euler.h"
#include "core/geometry/rotation.h"
#include "core/joints/landmark.h"

namespace romscope {
namespace {

// The skeleton at the anatomical zero, right side (z is mirrored for the left): each segment's
// origin in its parent's anatomical frame, its landmarks in its own frame (placed so that the
// ISB constructions give exactly this frame), and the joint centre with its parent.
struct SegmentSpec {
  Segment segment;
  std::optional<Segment> parent;
  Eigen::Vector3d origin_in_parent;
  Eigen::Vector3d joint_centre_in_parent;
  std::vector<std::pair<const char*, Eigen::Vector3d>> landmarks;
};

const std::vector<SegmentSpec>& skeleton() {
  using V = Eigen::Vector3d;
  static const std::vector<SegmentSpec> s = {
      {Segment::Pelvis,
       std::nullopt,
       V::Zero(),
       V::Zero(),
       {{"ASIS_R", {0, 0, 120}},
        {"ASIS_L", {0, 0, -120}},
        {"PSIS_R", {-150, 0, 45}},
        {"PSIS_L", {-150, 0, -45}}}},
      {Segment::Femur,
       Segment::Pelvis,
       {-30, -80, 85},
       {-30, -80, 85},
       {{"HJC", {0, 0, 0}}, {"LE", {0, -420, 45}}, {"ME", {0, -420, -45}}}},
      {Segment::Tibia,
       Segment::Femur,
       {0, -810, 0},
       {0, -420, 0},
       {{"LM", {0, 0, 35}}, {"MM", {0, 0, -35}}, {"LC", {0, 390, 40}}, {"MC", {0, 390, -40}}}},
      {Segment::Foot,
       Segment::Tibia,
       {-50, -45, 0},
       {0, 0, 0},
       {{"CAL", {0, 0, 0}}, {"MH1", {180, 0, -40}}, {"MH5", {180, 0, 40}}}},
      {Segment::Thorax,
       Segment::Pelvis,
       {60, 450, 0},
       {40, 380, 0},
       {{"IJ", {0, 0, 0}}, {"C7", {-120, 0, 0}}, {"PX", {20, -180, 0}}, {"T8", {-140, -180, 0}}}},
      {Segment::Head,
       Segment::Thorax,
       {-40, 180, 0},
       {-40, 120, 0},
       {{"TRAG_R", {0, 0, 70}},
        {"TRAG_L", {0, 0, -70}},
        {"IO_R", {80, 0, 35}},
        {"IO_L", {80, 0, -35}}}},
      {Segment::Humerus,
       Segment::Thorax,
       {-40, -20, 180},
       {-40, -20, 180},
       {{"GH", {0, 0, 0}}, {"EL", {0, -300, 30}}, {"EM", {0, -300, -30}}}},
      {Segment::Forearm,
       Segment::Humerus,
       {0, -560, 0},
       {0, -300, 0},
       {{"US", {0, 0, 0}}, {"RS", {0, 0, 50}}}},
      {Segment::Hand,
       Segment::Forearm,
       {0, -90, 25},
       {0, 0, 25},
       {{"MCP2", {0, 0, 40}}, {"MCP5", {0, 0, -40}}}},
  };
  return s;
}

const SegmentSpec& spec(Segment seg) {
  for (const auto& s : skeleton())
    if (s.segment == seg) return s;
  return skeleton().front();
}

Eigen::Vector3d mirrored(Eigen::Vector3d v, Side side, bool bilateral) {
  if (bilateral && side == Side::Left) v.z() = -v.z();
  return v;
}

// The zero-pose anatomical frame of a segment in body coordinates (pelvis frame).
RigidFrame zeroFrame(Segment seg, Side side) {
  const SegmentSpec& s = spec(seg);
  RigidFrame f;
  if (!s.parent) return f;
  const RigidFrame parent = zeroFrame(*s.parent, side);
  f.R = parent.R;
  f.o_mm = parent.toParent(mirrored(s.origin_in_parent, side, segmentIsBilateral(seg)));
  return f;
}

RigidFrame compose(const RigidFrame& a, const RigidFrame& b) {  // a ∘ b
  return {a.R * b.R, a.R * b.o_mm + a.o_mm};
}

Eigen::Matrix3d randomRotation(std::mt19937& rng, double min_deg, double max_deg) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d axis(n(rng), n(rng), n(rng));
  axis.normalize();
  std::uniform_real_distribution<double> u(min_deg, max_deg);
  return expSO3(axis * u(rng) * kRadPerDeg);
}

}  // namespace

AnatomicalSubject::AnatomicalSubject(const AnatomicalSubjectConfig& config)
    : config_(config), preset_(jointPreset(config.joint, config.side)) {
  const Side side = config.side;
  const auto [ps, ds] = jointSegments(config.joint);
  std::mt19937 rng(config.seed);
  // asymmetric (inter-marker distances 79–138 mm, at least 6 mm apart), so labeling is unique
  const Eigen::Vector3d site_markers[4] = {{0, 0, 0}, {125, 0, 0}, {20, 90, 0}, {85, 40, 55}};
  int index = 0;
  for (SegmentModel* m : {&proximal_, &distal_}) {
    m->segment = index == 0 ? ps : ds;
    m->side = segmentSide(m->segment, side);
    m->zero = zeroFrame(m->segment, side);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& [k, p] : spec(m->segment).landmarks) centroid += p;
    centroid /= static_cast<double>(spec(m->segment).landmarks.size());
    m->carrier.R = randomRotation(rng, config.misalign_min_deg, config.misalign_max_deg);
    m->carrier.o_mm = mirrored(centroid + Eigen::Vector3d(60, 0, 50), side, true);
    const std::string name = std::string(segmentName(m->segment)) + (index == 0 ? "_p" : "_d");
    MarkerSetCarrier c;
    c.def.name = name;
    c.segment = m->segment;
    c.side = m->side;
    for (int k = 0; k < 4; ++k) {
      m->carrier_markers.push_back(site_markers[k]);
      m->labels.push_back(name + ".M" + std::to_string(k + 1));
    }
    c.labels = m->labels;
    if (config.layouts_in_marker_set) c.def.markers_mm = m->carrier_markers;
    marker_set_.carriers.push_back(c);
    ++index;
  }
  distal_in_proximal_ = {proximal_.zero.R.transpose() * distal_.zero.R,
                         proximal_.zero.fromParent(distal_.zero.o_mm)};
  for (const auto& s : skeleton()) {
    const bool bi = segmentIsBilateral(s.segment);
    const RigidFrame zero = zeroFrame(s.segment, side);
    for (const auto& [abbr, p] : s.landmarks) {
      const std::string key = parseLandmarkKey(abbr) ? std::string(abbr) : landmarkKey(abbr, side);
      const bool centre = parseLandmarkKey(key)->info->joint_centre;
      if (centre && !config.landmark_joint_centres) continue;
      landmarks_body_[key] = zero.toParent(mirrored(p, side, bi));
      marker_set_.landmarks[key] = "LM." + key;
    }
  }
}

JointSkeleton jointSkeleton(Joint joint, Side side, bool joint_centres) {
  const auto [ps, ds] = jointSegments(joint);
  const RigidFrame prox = zeroFrame(ps, side), dist = zeroFrame(ds, side);
  JointSkeleton out;
  out.centre_mm = mirrored(spec(ds).joint_centre_in_parent, side,
                           segmentIsBilateral(ps) || segmentIsBilateral(ds));
  out.distal_origin_mm = prox.fromParent(dist.o_mm);
  for (const auto& s : skeleton()) {
    const RigidFrame zero = zeroFrame(s.segment, side);
    for (const auto& [abbr, p] : s.landmarks) {
      const std::string key = parseLandmarkKey(abbr) ? std::string(abbr) : landmarkKey(abbr, side);
      if (parseLandmarkKey(key)->info->joint_centre && !joint_centres) continue;
      out.landmarks[key] =
          prox.fromParent(zero.toParent(mirrored(p, side, segmentIsBilateral(s.segment))));
    }
  }
  return out;
}

double AnatomicalSubject::misalignmentDeg(int which) const {
  const auto& m = which == 0 ? proximal_ : distal_;
  return rotationAngleBetween(Eigen::Matrix3d::Identity(), m.carrier.R) * kDegPerRad;
}

Eigen::Matrix3d AnatomicalSubject::jointRotation(const Eigen::Vector3d& raw_deg) const {
  const Eigen::Matrix3d R = composeEuler(preset_.sequence, raw_deg * kRadPerDeg);
  return presetRotation(preset_, R);  // left: M·R·M, whose mirror image reads raw_deg
}

TrcData AnatomicalSubject::emptyTrial(std::size_t frames) const {
  TrcData trc;
  trc.data_rate_hz = trc.camera_rate_hz = config_.rate_hz;
  for (const auto* m : {&proximal_, &distal_})
    for (const auto& l : m->labels) trc.labels.push_back(l);
  trc.coords_mm.reserve(frames * trc.labels.size() * 3);
  return trc;
}

void AnatomicalSubject::addMarkers(TrcData& trc, std::size_t frame, const RigidFrame& prox_g,
                                   const Eigen::Matrix3d& R_J, bool, std::uint64_t key) const {
  std::mt19937 rng(static_cast<std::uint32_t>(config_.seed * 7919u + key * 104729u + frame));
  std::normal_distribution<double> noise(0, config_.noise.perAxisSdMm());
  const Eigen::Vector3d c = spec(distal_.segment).joint_centre_in_parent;
  const Eigen::Vector3d centre =
      mirrored(c, config_.side,
               segmentIsBilateral(proximal_.segment) || segmentIsBilateral(distal_.segment));
  const RigidFrame dist_in_prox{distal_in_proximal_.R * R_J,
                                centre + R_J * (distal_in_proximal_.o_mm - centre)};
  const RigidFrame dist_g = compose(prox_g, dist_in_prox);
  trc.frame_numbers.push_back(static_cast<long>(frame + 1));
  trc.times_s.push_back(static_cast<double>(frame) / config_.rate_hz);
  for (const auto& [m, g] : {std::pair{&proximal_, prox_g}, std::pair{&distal_, dist_g}})
    for (const auto& p : m->carrier_markers) {
      Eigen::Vector3d x = compose(g, m->carrier).toParent(p);
      if (config_.noise.rms3d_mm > 0) x += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      trc.coords_mm.insert(trc.coords_mm.end(), {x.x(), x.y(), x.z()});
    }
}

namespace {

// The body (pelvis frame) in tracker coordinates: facing the camera obliquely, 1.4 m away.
RigidFrame bodyPose(double t, double sway) {
  RigidFrame b;
  b.R = expSO3(Eigen::Vector3d(0.3, 1.0, -0.2) * 0.5) *
        expSO3(Eigen::Vector3d(1, 0, 0.5).normalized() * sway * 0.15 * kRadPerDeg *
               std::sin(2 * kPi * 0.3 * t));
  b.o_mm = Eigen::Vector3d(100, -200, -1400) +
           sway * Eigen::Vector3d(1.5, 0.5, 1.0) * std::sin(2 * kPi * 0.25 * t);
  return b;
}

// The proximal segment's own movement during a motion or functional trial.
RigidFrame proximalMotion(double t) {
  RigidFrame m;
  m.R = expSO3(Eigen::Vector3d(0.3, 1, 0.2).normalized() * 8 * kRadPerDeg *
               std::sin(2 * kPi * 0.2 * t));
  m.o_mm = Eigen::Vector3d(20, 5, -10) * std::sin(2 * kPi * 0.15 * t);
  return m;
}

}  // namespace

TrcData AnatomicalSubject::staticTrial(double seconds) const {
  const auto frames = static_cast<std::size_t>(std::lround(seconds * config_.rate_hz));
  TrcData trc = emptyTrial(frames);
  for (const auto& [key, p] : landmarks_body_) trc.labels.push_back(marker_set_.landmarks.at(key));
  std::mt19937 rng(config_.seed * 31u + 7u);
  std::normal_distribution<double> noise(0, config_.noise.perAxisSdMm());
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / config_.rate_hz;
    const RigidFrame body = bodyPose(t, 1.0);
    addMarkers(trc, f, compose(body, proximal_.zero), Eigen::Matrix3d::Identity(), true, 1);
    for (const auto& [key, p] : landmarks_body_) {
      Eigen::Vector3d x = body.toParent(p);
      if (config_.noise.rms3d_mm > 0) x += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      trc.coords_mm.insert(trc.coords_mm.end(), {x.x(), x.y(), x.z()});
    }
  }
  return trc;
}

SubjectTrial AnatomicalSubject::motionTrial(
    double seconds, const std::function<Eigen::Vector3d(double)>& raw_deg) const {
  const auto frames = static_cast<std::size_t>(std::lround(seconds * config_.rate_hz));
  SubjectTrial out;
  out.data = emptyTrial(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / config_.rate_hz;
    const Eigen::Vector3d raw = raw_deg(t);
    const RigidFrame prox = compose(compose(bodyPose(t, 0.0), proximal_.zero), proximalMotion(t));
    addMarkers(out.data, f, prox, jointRotation(raw), false, 2);
    out.truth_raw_deg.push_back(raw);
  }
  return out;
}

SubjectTrial AnatomicalSubject::functionalTrial(double seconds, double range_deg) const {
  const auto frames = static_cast<std::size_t>(std::lround(seconds * config_.rate_hz));
  SubjectTrial out;
  out.data = emptyTrial(frames);
  const bool hinge = config_.joint == Joint::Knee || config_.joint == Joint::Elbow;
  const double r = range_deg * kRadPerDeg;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / config_.rate_hz, ph = 2 * kPi * 0.25 * t;
    // hinge: flexion about the proximal Z (0 → range); ball: circles about X and Z (a star-arc)
    const Eigen::Vector3d w =
        hinge ? Eigen::Vector3d(0, 0, 0.5 * r * (1 - std::cos(ph)))
              : Eigen::Vector3d(0.5 * r * std::cos(ph), 0.1 * r * std::sin(2 * ph),
                                0.5 * r * std::sin(ph));
    const Eigen::Matrix3d R_J =
        config_.side == Side::Left && !hinge
            ? Eigen::Matrix3d(expSO3(Eigen::Vector3d(-w.x(), -w.y(), w.z())))
            : expSO3(w);
    const RigidFrame prox = compose(compose(bodyPose(t, 0.0), proximal_.zero), proximalMotion(t));
    addMarkers(out.data, f, prox, R_J, false, 3);
    out.truth_raw_deg.push_back(Eigen::Vector3d::Zero());
  }
  return out;
}

}  // namespace romscope
