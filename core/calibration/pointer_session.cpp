#include "core/calibration/pointer_session.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"

namespace romscope {

std::optional<PoseSample> observedPose(const CarrierDefinition& def, const CarrierObservation& obs,
                                       bool carrier_frame) {
  std::array<Eigen::Vector3d, kMaxCarrierMarkers> model, measured;
  std::size_t n = 0;
  for (std::size_t i = 0; i < def.markers_mm.size() && i < static_cast<std::size_t>(obs.count) &&
                          i < kMaxCarrierMarkers;
       ++i)
    if (obs.visible[i]) model[n] = def.markers_mm[i], measured[n++] = obs.position_mm[i];
  if (n < 3) return std::nullopt;
  const RigidFit fit = fitRigid(std::span(model.data(), n), std::span(measured.data(), n));
  if (!fit.ok || fit.ill_conditioned) return std::nullopt;
  if (!carrier_frame) return PoseSample{fit.R, fit.t};
  const auto frame = carrierFrame(def.markers_mm);
  if (!frame) return std::nullopt;
  return PoseSample{fit.R * *frame, fit.R * def.markers_mm[0] + fit.t};
}

bool jointHasFunctional(Joint joint) {
  return joint == Joint::Hip || joint == Joint::Shoulder || joint == Joint::Knee ||
         joint == Joint::Elbow;
}

namespace {

MarkerSet checkedSet(MarkerSet set, Joint joint, Side side) {
  for (const auto& c : set.carriers)
    if (c.segment && !c.hasLayout())
      throw CalibrationError("carrier \"" + c.def.name +
                             "\" has no markers_mm: a recording's strays are labelled by the "
                             "carriers' layouts");
  const auto [p, d] = jointSegments(joint);
  for (Segment seg : {p, d}) {
    const auto s = segmentSide(seg, side);
    const bool found = std::any_of(set.carriers.begin(), set.carriers.end(), [&](const auto& c) {
      return c.segment == seg && (!segmentIsBilateral(seg) || c.side == s);
    });
    if (!found)
      throw CalibrationError("the marker set has no carrier on the " +
                             (s ? std::string(sideName(*s)) + " " : std::string()) +
                             std::string(segmentName(seg)) + " (the " +
                             std::string(jointName(joint)) + "'s segments)");
  }
  return set;
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "none" : out;
}

}  // namespace

PointerSession::PointerSession(MarkerSet set, PointerDefinition pointer, Joint joint, Side side,
                               PointerSessionOptions options)
    : set_(checkedSet(std::move(set), joint, side)),
      pointer_(std::move(pointer)),
      joint_(joint),
      side_(side),
      options_(options),
      live_(set_, pointer_, options.live) {
  summary_.order = calibrationLandmarks(joint, side);
  summary_.functional = jointHasFunctional(joint);
  armNextMissing();
}

// Turning by more than max_turn_deg within the last hold window: a pivot, not a hold on skin.
bool PointerSession::pivoting(double time_s, const PoseSample& pointer) {
  while (!turns_.empty() && turns_.front().first < time_s - options_.live.hold_s)
    turns_.pop_front();
  turns_.emplace_back(time_s, pointer.R);
  double turned = 0;
  for (const auto& tr : turns_)
    turned = std::max(turned, rotationAngleBetween(tr.second, pointer.R) * kDegPerRad);
  return turned > options_.max_turn_deg;
}

void PointerSession::armNextMissing() {
  for (const auto& key : summary_.order)
    if (!live_.landmarks().count(key)) {
      live_.arm(key);
      return;
    }
}

void PointerSession::update(double time_s, std::span<const CarrierObservation> observations) {
  if (!t0_) t0_ = time_s;
  const double t = time_s - *t0_;
  ++summary_.frames;
  summary_.duration_s = t;
  const std::size_t n = set_.carriers.size();
  std::vector<std::optional<PoseSample>> carriers(n);
  for (std::size_t i = 0; i < n && i < observations.size(); ++i)
    if (set_.carriers[i].hasLayout())
      carriers[i] = observedPose(set_.carriers[i].def, observations[i], true);
  std::optional<PoseSample> pointer;
  if (observations.size() > n) pointer = observedPose(pointer_.carrier, observations[n], false);
  if (pointer) {
    ++summary_.pointer_frames;
    if (pivoting(t, *pointer)) {
      ++summary_.pivot_frames;
      pointer.reset();
    }
  }
  const std::optional<std::string> armed = live_.armed();
  live_.update(t, carriers, pointer);
  if (!armed || live_.armed()) return;
  summary_.taken.push_back({*armed, t});
  armNextMissing();
  if (live_.armed()) return;
  static_poses_ = carriers;   // the last one: the subject still stands as for the landmarks
  if (summary_.functional) {  // the movement follows
    live_.startFunctional(joint_, side_);
    summary_.functional_start_s = t;
  }
}

Calibration PointerSession::finish() {
  if (live_.recordingFunctional()) {
    summary_.functional_frames = live_.functionalFrames();
    summary_.functional_span_deg = live_.functionalSpanDeg();
    live_.stopFunctional();
  }
  std::vector<std::string> taken;
  for (const auto& l : summary_.taken) taken.push_back(l.key);
  for (std::size_t i = 0; i < summary_.order.size(); ++i) {
    if (live_.landmarks().count(summary_.order[i])) continue;
    throw CalibrationError("landmark " + summary_.order[i] + " (" + std::to_string(i + 1) + " of " +
                           std::to_string(summary_.order.size()) + " in the guided order " +
                           joined(summary_.order) +
                           ") was never held: the pointer's tip must rest still " +
                           std::to_string(options_.live.hold_s).substr(0, 3) +
                           " s on each landmark in that order; taken: " + joined(taken));
  }
  if (summary_.functional && summary_.functional_span_deg < options_.min_functional_deg) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "no functional movement of the %s after the last landmark (%s, taken at "
                  "%.1f s): %d frames covering %.1f° of motion, at least %.0f° needed (%s)",
                  std::string(jointName(joint_)).c_str(), taken.back().c_str(),
                  summary_.functional_start_s, summary_.functional_frames,
                  summary_.functional_span_deg, options_.min_functional_deg,
                  joint_ == Joint::Hip || joint_ == Joint::Shoulder
                      ? "circles of ±45° for the SCoRE centre"
                      : "flexion 0–90° and back for the SARA axis");
    throw CalibrationError(text);
  }
  Calibration cal = live_.compute();
  for (auto& seg : cal.segments)
    for (std::size_t c = 0; c < set_.carriers.size() && c < static_poses_.size(); ++c)
      if (set_.carriers[c].def.name == seg.carrier && static_poses_[c])
        seg.static_pose = {static_poses_[c]->R, static_poses_[c]->o_mm};
  return cal;
}

}  // namespace romscope
