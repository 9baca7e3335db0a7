#include "core/calibration/live_calibration.h"

#include <algorithm>
#include <cmath>

#include "core/calibration/calibration_error.h"
#include "core/joints/landmark.h"

namespace romscope {

namespace {

std::vector<std::string> segmentLandmarks(Segment segment, Side side) {
  const auto k = [&](const char* a) { return landmarkKey(a, side); };
  switch (segment) {
    case Segment::Pelvis:
      return {"ASIS_R", "ASIS_L", "PSIS_R", "PSIS_L"};
    case Segment::Femur:
      return {"ASIS_R", "ASIS_L", "PSIS_R", "PSIS_L", k("LE"), k("ME")};
    case Segment::Tibia:
      return {k("LC"), k("MC"), k("LM"), k("MM")};
    case Segment::Foot:
      return {k("CAL"), k("MH1"), k("MH5")};
    case Segment::Thorax:
      return {"IJ", "PX", "C7", "T8"};
    case Segment::Humerus:
      return {k("EL"), k("EM"), k("GH")};  // GH: pointed at as an estimate (see the header)
    case Segment::Forearm:
      return {k("EL"), k("EM"), k("RS"), k("US")};
    case Segment::Hand:
      return {k("RS"), k("US"), k("MCP2"), k("MCP5")};
    case Segment::Head:
      return {"TRAG_R", "TRAG_L", "IO_R", "IO_L"};
  }
  return {};
}

}  // namespace

std::vector<std::string> calibrationLandmarks(Joint joint, Side side) {
  const auto [p, d] = jointSegments(joint);
  std::vector<std::string> out;
  for (Segment seg : {p, d})
    for (const auto& key : segmentLandmarks(seg, side))
      if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
  return out;
}

LiveCalibration::LiveCalibration(MarkerSet set, PointerDefinition pointer,
                                 LiveCalibrationOptions options)
    : set_(std::move(set)), pointer_(std::move(pointer)), options_(options) {
  if (!pointer_.tip_mm)
    throw CalibrationError("the pointer \"" + pointer_.carrier.name +
                           "\" has no tip yet: pivot-calibrate it first (romscope pivot)");
  last_carriers_.assign(set_.carriers.size(), std::nullopt);
}

int LiveCalibration::carrierIndex(Segment segment, std::optional<Side> side) const {
  for (std::size_t i = 0; i < set_.carriers.size(); ++i)
    if (set_.carriers[i].segment == segment &&
        (!segmentIsBilateral(segment) || set_.carriers[i].side == side))
      return static_cast<int>(i);
  return -1;
}

void LiveCalibration::update(double time_s, std::span<const std::optional<PoseSample>> carriers,
                             const std::optional<PoseSample>& pointer) {
  now_s_ = time_s;
  for (std::size_t i = 0; i < last_carriers_.size(); ++i)
    last_carriers_[i] = i < carriers.size() ? carriers[i] : std::nullopt;
  last_pointer_ = pointer;
  if (recording_) {
    const auto [ps, ds] = jointSegments(recording_->joint);
    const int p = carrierIndex(ps, segmentSide(ps, recording_->side));
    const int d = carrierIndex(ds, segmentSide(ds, recording_->side));
    if (p >= 0 && d >= 0 && last_carriers_[static_cast<std::size_t>(p)] &&
        last_carriers_[static_cast<std::size_t>(d)]) {
      recording_->proximal.push_back(*last_carriers_[static_cast<std::size_t>(p)]);
      recording_->distal.push_back(*last_carriers_[static_cast<std::size_t>(d)]);
    }
  }
  if (!armed_) return;
  if (!pointer) {  // the tip must be seen for the whole hold
    hold_tips_.clear();
    hold_local_.clear();
    hold_carriers_.clear();
    return;
  }
  const Eigen::Vector3d tip = pointer->R * *pointer_.tip_mm + pointer->o_mm;
  if (last_taken_tip_) {  // the tip is still on the landmark just taken
    if ((tip - *last_taken_tip_).norm() < options_.departure_mm) return;
    last_taken_tip_.reset();
  }
  // still relative to the bone touched (its carrier), so that the subject's sway does not count
  const auto key = parseLandmarkKey(*armed_);
  int own = carrierIndex(key->info->segment, key->side);
  if (own >= 0 && !last_carriers_[static_cast<std::size_t>(own)]) own = -1;
  for (std::size_t c = 0; c < last_carriers_.size() && own < 0; ++c)  // no carrier on that bone
    if (last_carriers_[c]) own = static_cast<int>(c);
  const auto& ref = own >= 0 ? last_carriers_[static_cast<std::size_t>(own)] : std::nullopt;
  const Eigen::Vector3d local = ref ? Eigen::Vector3d(ref->R.transpose() * (tip - ref->o_mm)) : tip;
  if (!hold_local_.empty()) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& t : hold_local_) mean += t;
    mean /= static_cast<double>(hold_local_.size());
    if ((local - mean).norm() > options_.still_mm) {  // moved: the window starts again
      hold_tips_.clear();
      hold_local_.clear();
      hold_carriers_.clear();
    }
  }
  if (hold_tips_.empty()) hold_start_s_ = time_s;
  hold_tips_.push_back(tip);
  hold_local_.push_back(local);
  hold_carriers_.push_back(last_carriers_);
  if (time_s - hold_start_s_ >= options_.hold_s) finishHold();
}

void LiveCalibration::arm(const std::string& key) {
  if (!parseLandmarkKey(key)) throw CalibrationError("\"" + key + "\" is not an ISB landmark key");
  armed_ = key;
  hold_tips_.clear();
  hold_local_.clear();
  hold_carriers_.clear();
}

void LiveCalibration::digitiseNow() {
  if (armed_ && !hold_tips_.empty()) finishHold();
}

double LiveCalibration::holdProgress() const {
  if (!armed_ || hold_tips_.empty()) return 0;
  return std::clamp((now_s_ - hold_start_s_) / options_.hold_s, 0.0, 1.0);
}

// The held tip, in every carrier seen in all of the window's frames, averaged.
void LiveCalibration::finishHold() {
  DigitisedLandmark lm;
  lm.key = *armed_;
  lm.samples = static_cast<int>(hold_tips_.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& t : hold_local_) mean += t;
  mean /= static_cast<double>(hold_local_.size());
  double sq = 0;
  for (const auto& t : hold_local_) sq += (t - mean).squaredNorm();
  lm.spread_mm = std::sqrt(sq / static_cast<double>(hold_local_.size()));
  for (std::size_t c = 0; c < set_.carriers.size(); ++c) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    bool all = true;
    for (std::size_t i = 0; i < hold_tips_.size() && all; ++i) {
      const auto& pose = hold_carriers_[i][c];
      if (!pose)
        all = false;
      else
        sum += pose->R.transpose() * (hold_tips_[i] - pose->o_mm);
    }
    if (all)
      lm.in_carrier[set_.carriers[c].def.name] = sum / static_cast<double>(hold_tips_.size());
  }
  landmarks_[lm.key] = lm;
  last_taken_tip_ = hold_tips_.back();
  armed_.reset();
  hold_tips_.clear();
  hold_local_.clear();
  hold_carriers_.clear();
}

std::optional<Eigen::Vector3d> LiveCalibration::tipIn(const std::string& carrier) const {
  if (!last_pointer_) return std::nullopt;
  for (std::size_t c = 0; c < set_.carriers.size(); ++c)
    if (set_.carriers[c].def.name == carrier && last_carriers_[c]) {
      const Eigen::Vector3d tip = last_pointer_->R * *pointer_.tip_mm + last_pointer_->o_mm;
      return last_carriers_[c]->R.transpose() * (tip - last_carriers_[c]->o_mm);
    }
  return std::nullopt;
}

void LiveCalibration::startFunctional(Joint joint, Side side) {
  recording_ = Recording{joint, side, {}, {}};
}

void LiveCalibration::stopFunctional() {
  if (!recording_) return;
  // a new recording of the same joint replaces the old one
  std::erase_if(functional_, [&](const Recording& r) {
    return r.joint == recording_->joint && r.side == recording_->side;
  });
  functional_.push_back(std::move(*recording_));
  recording_.reset();
}

double LiveCalibration::functionalSpanDeg() const {
  if (!recording_ || recording_->proximal.size() < 2) return 0;
  return motionSpanDeg(recording_->proximal, recording_->distal);
}

int LiveCalibration::functionalFrames() const {
  return recording_ ? static_cast<int>(recording_->proximal.size()) : 0;
}

Calibration LiveCalibration::compute() const {
  Calibration cal;
  cal.marker_set = set_;
  cal.gate_residual_mm = 1.5;  // no static trial to scale it from: the documented floor
  cal.gate_distance_mm = 3.0;
  for (std::size_t c = 0; c < set_.carriers.size(); ++c) {
    const MarkerSetCarrier& k = set_.carriers[c];
    if (!k.segment) continue;
    if (!k.hasLayout())
      throw CalibrationError("carrier \"" + k.def.name +
                             "\" has no markers_mm: a live calibration needs the layout");
    SegmentCalibration s;
    s.segment = *k.segment;
    s.side = k.side;
    s.carrier = k.def.name;
    s.layout = carrierInOwnFrame(k.def);
    for (std::size_t i = 0; i < k.def.markers_mm.size(); ++i) s.labels.push_back(k.label(i));
    for (const auto& [key, lm] : landmarks_)
      if (const auto it = lm.in_carrier.find(k.def.name); it != lm.in_carrier.end())
        s.landmarks[key] = it->second;
    if (last_carriers_[c]) s.static_pose = {last_carriers_[c]->R, last_carriers_[c]->o_mm};
    cal.segments.push_back(std::move(s));
  }
  std::vector<FunctionalPoses> functional;
  for (const auto& r : functional_)
    functional.push_back({r.joint, r.side, r.proximal, r.distal, "live"});
  completeCalibration(cal, functional);
  for (const auto& [key, lm] : landmarks_)
    cal.methods.push_back({key, "pointer",
                           "spread " + std::to_string(lm.spread_mm).substr(0, 4) + " mm over " +
                               std::to_string(lm.samples) + " frames",
                           "live"});
  return cal;
}

}  // namespace romscope
