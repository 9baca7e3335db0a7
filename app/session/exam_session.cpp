#include "app/session/exam_session.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/calibration/calibration_error.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/pointer_session.h"
#include "core/geometry/rigid_fit.h"
#include "core/measure/calibrated.h"
#include "core/sim/exam_model.h"
#include "core/tracking/marker_noise.h"

namespace romscope::app {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::size_t plotCapacity(const ExamSettings& s) {
  return static_cast<std::size_t>(std::max(1.0, s.plot_seconds) * 130.0);  // ≥ 120 Hz trackers
}

}  // namespace

ExamSettings defaultExamSettings() {
  ExamSettings s;
  s.carriers = {ExamConfig::defaultProximalCarrier(), ExamConfig::defaultDistalCarrier()};
  s.proximal = 0;
  s.distal = 1;
  return s;
}

ExamSession::ExamSession(ExamSettings settings)
    : settings_(std::move(settings)), isb_preset_(jointPreset(settings_.joint, settings_.side)) {
  rebuild();
}

void ExamSession::apply(ExamSettings settings) {
  settings_ = std::move(settings);
  rebuild();
}

void ExamSession::rebuild() {
  const int n = static_cast<int>(settings_.carriers.size());
  settings_.distal = std::clamp(settings_.distal, 0, std::max(0, n - 1));
  settings_.proximal = std::clamp(settings_.proximal, 0, std::max(0, n - 1));
  const bool two = settings_.two_carrier && n >= 2 && settings_.proximal != settings_.distal &&
                   settings_.mode == AngleMode::Isb;
  isb_preset_ = jointPreset(settings_.joint, settings_.side, AngleMode::Isb);
  preset_.reset();
  PipelineConfig config;
  if (settings_.custom_sequence) {
    config.sequence = *settings_.custom_sequence;
  } else {
    preset_ = jointPreset(settings_.joint, settings_.side, settings_.mode);
    config.preset = preset_;
  }
  if (n > 0) config.distal = settings_.carriers[static_cast<std::size_t>(settings_.distal)];
  if (two) config.proximal = settings_.carriers[static_cast<std::size_t>(settings_.proximal)];
  calibrated_ = applyCalibration(&config);
  calibration_used_ = calibrated_ ? calibrationUsed(formatCalibrationJson(*settings_.calibration))
                                  : CalibrationUsed{};
  config.marker_sigma_mm = MarkerNoiseSpec{settings_.noise_mm}.perAxisSdMm();
  run_ = std::make_unique<ExamRun>(
      config, StillnessRule{settings_.neutral_seconds, settings_.stillness_limit_deg});
  const int carriers = static_cast<int>(settings_.carriers.size());
  // every carrier on the subject is labeled (so the technician sees all of them); the pipeline
  // takes the distal and proximal observations from that list
  std::vector<CarrierDefinition> observed = settings_.carriers;
  if (settings_.pointer) observed.push_back(settings_.pointer->carrier);  // labeled last
  observer_ = std::make_unique<FrameObserver>(observed);
  observed_carrier_.clear();
  for (int c = 0; c < carriers; ++c) observed_carrier_.push_back(c);
  obs_.assign(observed.size(), CarrierObservation{});
  pointer_pose_.reset();
  if (!settings_.pointer || carriers < 2) {
    workflow_.end();
  } else if (!workflow_.active() || workflow_.joint() != settings_.joint ||
             workflow_.side() != settings_.side) {
    workflow_.begin(settings_.joint, settings_.side,
                    settings_.carriers[static_cast<std::size_t>(settings_.proximal)],
                    settings_.carriers[static_cast<std::size_t>(settings_.distal)],
                    *settings_.pointer);
  }
  for (auto& s : series_) s = TimeSeries(plotCapacity(settings_));
  rom_.reset();
  neutral_stillness_deg_ = 0;
  last_ = AngleFrame{};
  joint_rotation_.reset();
  carrier_diag_.assign(static_cast<std::size_t>(carriers), CarrierDiagnostic{});
  for (int c = 0; c < carriers; ++c) {
    carrier_diag_[static_cast<std::size_t>(c)].name =
        settings_.carriers[static_cast<std::size_t>(c)].name;
    carrier_diag_[static_cast<std::size_t>(c)].count =
        static_cast<int>(settings_.carriers[static_cast<std::size_t>(c)].markers_mm.size());
  }
  residual_recent_.assign(static_cast<std::size_t>(carriers), {});
  for (auto& r : residual_recent_) r.fill(kNan);
  residual_head_.assign(static_cast<std::size_t>(carriers), 0);
  if (calibrated_) readyFromCalibration();
}

bool ExamSession::applyCalibration(PipelineConfig* config) {
  calibration_message_.clear();
  fit_check_.reset();
  if (settings_.calibration != refused_calibration_) {
    calibration_refusal_.reset();
    refused_calibration_.reset();
  }
  if (!settings_.calibration) return false;
  if (calibration_refusal_) {
    calibration_message_ = calibrationMisfitText(*calibration_refusal_);
    return false;
  }
  if (!config->preset || settings_.mode != AngleMode::Isb) {
    calibration_message_ = "the calibration applies to ISB presets (two carriers)";
    return false;
  }
  try {
    const CalibratedJoint cj =
        calibratedJoint(*settings_.calibration, *config->preset, settings_.anatomical_zero);
    *config = cj.config;
    uncalibrated_ = settings_;  // to go back to, should the calibration not fit
    fit_check_.emplace(settings_.calibration->gate_residual_mm,
                       static_cast<int>(cj.config.proximal->markers_mm.size() +
                                        cj.config.distal.markers_mm.size()));
    // the calibrated carriers are the ones on the subject
    settings_.carriers = {*cj.config.proximal, cj.config.distal};
    settings_.proximal = 0;
    settings_.distal = 1;
    settings_.two_carrier = true;
    static_distal_ = cj.distal->static_pose;
    static_proximal_ = cj.proximal->static_pose;
    return true;
  } catch (const CalibrationError& e) {
    calibration_message_ = e.what();
    return false;
  }
}

// With a calibration the neutral is the anatomical zero (none to capture) or the static pose.
void ExamSession::readyFromCalibration() {
  if (!settings_.anatomical_zero) {
    std::array<CarrierObservation, 2> obs;
    const RigidFrame* poses[2] = {&static_proximal_, &static_distal_};
    for (int c = 0; c < 2; ++c) {
      const auto& def = settings_.carriers[static_cast<std::size_t>(c)];
      obs[static_cast<std::size_t>(c)].count = static_cast<int>(def.markers_mm.size());
      for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
        obs[static_cast<std::size_t>(c)].visible[i] = true;
        obs[static_cast<std::size_t>(c)].position_mm[i] = poses[c]->toParent(def.markers_mm[i]);
      }
    }
    run_->setNeutral(obs[1], &obs[0]);
  }
  neutral_stillness_deg_ = 0;
}

void ExamSession::discontinuity() {
  for (auto& s : series_) s.clear();
  observer_->reset();
}

void ExamSession::captureNeutral() {
  if (calibrated_) return;  // the calibration fixes the zero
  run_->captureNeutral();   // drops a running trial
  rom_.reset();
}

NeutralState ExamSession::neutralState() const {
  switch (run_->phase()) {
    case ExamPhase::NeedsNeutral:
      return NeutralState::None;
    case ExamPhase::CapturingNeutral:
      return NeutralState::Capturing;
    case ExamPhase::Ready:
    case ExamPhase::Trial:
      return NeutralState::Ready;
  }
  return NeutralState::None;
}

void ExamSession::startExam() {
  trial_refusal_.clear();
  if (const auto& before = trialCalibration(settings_.side)) {
    trial_refusal_ = calibrationMismatch(settings_.side, *before, calibration_used_);
    if (!trial_refusal_.empty()) return;
  }
  TrialSpec spec;
  spec.side = settings_.side;
  spec.mode = trial_mode_;
  if (run_->startTrial(std::move(spec))) rom_.reset();
}

void ExamSession::stopExam() {
  if (!run_->trialRunning()) return;
  appendTrial(&measurements_, &traces_, run_->stopTrial(), run_->trialTrace());
  side_calibration_[static_cast<std::size_t>(settings_.side)] = calibration_used_;
}

const ClinicalAngle* ExamSession::clinical(int k) const {
  return preset_ ? &preset_->angles[static_cast<std::size_t>(k)] : nullptr;
}

std::string ExamSession::angleName(int k, bool chinese) const {
  if (const ClinicalAngle* a = clinical(k)) return chinese ? a->name_zh : a->name;
  const char axis = "XYZ"[sequence().axes[static_cast<std::size_t>(k)]];
  return std::string("a") + char('1' + k) + " (" + axis + ")";
}

void ExamSession::process(const TrackerFrame& frame) {
  if (t0_ns_ < 0) t0_ns_ = frame.host_time_ns;
  time_s_ = static_cast<double>(frame.host_time_ns - t0_ns_) * 1e-9;
  device_frame_ = frame.device_frame;
  last_tracker_frame_ = frame;
  ++frames_;
  const LabelingResult& labels = observer_->observe(frame, &obs_);
  updateDiagnostics(frame, labels);
  if (workflow_.active()) feedWorkflow();

  const MeasurementPipeline& pipeline = run_->pipeline();
  const bool two = pipeline.twoCarrier();
  const CarrierObservation& dist = obs_[static_cast<std::size_t>(settings_.distal)];
  const CarrierObservation* prox =
      two ? &obs_[static_cast<std::size_t>(settings_.proximal)] : nullptr;
  joint_rotation_.reset();
  const bool capturing = run_->phase() == ExamPhase::CapturingNeutral;
  last_ = run_->process(dist, prox, frame.device_frame, time_s_);
  if (fit_check_) {
    checkCalibrationFit(frame);
    if (!fit_check_ && !calibrated_) return;  // refused: rebuilt without it, from the next frame
  }
  if (capturing && run_->phase() == ExamPhase::Ready)
    neutral_stillness_deg_ = pipeline.neutralDistal().stillness_deg;
  if (last_.valid) {
    const CarrierPose pd = pipeline.solveDistal(dist);
    const CarrierPose pp = prox ? pipeline.solveProximal(*prox) : CarrierPose{};
    joint_rotation_ = pipeline.jointRotation(pd, prox ? &pp : nullptr);
    if (run_->trialRunning()) rom_.add(last_.clinical_deg, frame.device_frame, time_s_);
  }
  for (int k = 0; k < 3; ++k)
    series_[static_cast<std::size_t>(k)].push(time_s_, last_.valid ? last_.clinical_deg[k] : kNan);
}

// The calibration's residual gate on the markers in view: once decided, it either stays (the
// check ends) or is refused, and the session goes back to the carriers it was given.
void ExamSession::checkCalibrationFit(const TrackerFrame& frame) {
  fit_check_->add(last_, frame.stray_count);
  if (!fit_check_->decided()) return;
  const std::optional<CalibrationMisfit> misfit = fit_check_->misfit();
  fit_check_.reset();
  if (!misfit) return;
  calibration_refusal_ = misfit;
  refused_calibration_ = settings_.calibration;
  ExamSettings back = uncalibrated_;
  back.calibration = settings_.calibration;
  settings_ = back;
  rebuild();
}

// The carriers' poses (carrier frames) and the pointer's (its definition's coordinates, where its
// tip is given) for the live calibration.
void ExamSession::feedWorkflow() {
  const auto p = static_cast<std::size_t>(settings_.proximal);
  const auto d = static_cast<std::size_t>(settings_.distal);
  const auto prox = observedPose(settings_.carriers[p], obs_[p], true);
  const auto dist = observedPose(settings_.carriers[d], obs_[d], true);
  pointer_pose_ = observedPose(settings_.pointer->carrier, obs_.back(), false);
  workflow_.update(time_s_, prox, dist, pointer_pose_);
}

void ExamSession::updateDiagnostics(const TrackerFrame& frame, const LabelingResult& labels) {
  updateMarkerDiagnostics(frame, labels);
  for (int c = 0; c < static_cast<int>(settings_.carriers.size()); ++c)
    updateCarrierDiagnostic(c, labels);
}

// Every stray marker of the frame, with the carrier and marker it was labelled as (-1: none).
void ExamSession::updateMarkerDiagnostics(const TrackerFrame& frame, const LabelingResult& labels) {
  const int n = static_cast<int>(settings_.carriers.size());
  markers_.clear();
  std::array<std::int8_t, kMaxStrays> owner_carrier;
  std::array<std::int8_t, kMaxStrays> owner_marker;
  owner_carrier.fill(-1);
  owner_marker.fill(-1);
  for (int c = 0; c < n && c < labels.carrier_count; ++c) {
    const CarrierLabel& l = labels.carriers[static_cast<std::size_t>(c)];
    for (int i = 0; i < l.count; ++i) {
      const int s = l.stray[static_cast<std::size_t>(i)];
      if (s < 0 || s >= kMaxStrays) continue;
      owner_carrier[static_cast<std::size_t>(s)] = static_cast<std::int8_t>(c);
      owner_marker[static_cast<std::size_t>(s)] = static_cast<std::int8_t>(i);
    }
  }
  for (int s = 0; s < frame.stray_count; ++s) {
    const StrayMarker& m = frame.strays[static_cast<std::size_t>(s)];
    MarkerDiagnostic d;
    d.position_mm = Eigen::Vector3d(m.x_mm, m.y_mm, m.z_mm);
    d.out_of_volume = m.out_of_volume;
    d.carrier = owner_carrier[static_cast<std::size_t>(s)];
    d.marker = owner_marker[static_cast<std::size_t>(s)];
    markers_.push_back(d);
  }
  unassigned_ = labels.unassigned;
}

// Carrier c's visibility, distance errors, fit, the residuals of its markers and the slip flag.
void ExamSession::updateCarrierDiagnostic(int c, const LabelingResult& labels) {
  CarrierDiagnostic& cd = carrier_diag_[static_cast<std::size_t>(c)];
  const CarrierDefinition& def = settings_.carriers[static_cast<std::size_t>(c)];
  const CarrierObservation& o = obs_[static_cast<std::size_t>(c)];
  const CarrierLabel* l =
      c < labels.carrier_count ? &labels.carriers[static_cast<std::size_t>(c)] : nullptr;
  cd.visible = o.visibleCount();
  cd.ambiguous = l && l->ambiguous;
  cd.distance_rms_mm = l ? l->distance_rms_mm : 0;
  std::uint8_t bits = 0;
  std::array<Eigen::Vector3d, kMaxCarrierMarkers> model, measured;
  std::array<int, kMaxCarrierMarkers> which{};
  int k = 0;
  for (int i = 0; i < o.count && i < kMaxCarrierMarkers; ++i) {
    cd.visible_now[static_cast<std::size_t>(i)] = o.visible[static_cast<std::size_t>(i)];
    cd.distance_error_mm[static_cast<std::size_t>(i)] = 0;
    if (!o.visible[static_cast<std::size_t>(i)]) continue;
    bits = static_cast<std::uint8_t>(bits | (1u << i));
    model[static_cast<std::size_t>(k)] = def.markers_mm[static_cast<std::size_t>(i)];
    measured[static_cast<std::size_t>(k)] = o.position_mm[static_cast<std::size_t>(i)];
    which[static_cast<std::size_t>(k)] = i;
    ++k;
  }
  // inter-marker distance errors against the definition (worst pair per marker)
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b) {
      const auto ia = static_cast<std::size_t>(which[static_cast<std::size_t>(a)]);
      const auto ib = static_cast<std::size_t>(which[static_cast<std::size_t>(b)]);
      const double e = std::abs(
          (measured[static_cast<std::size_t>(a)] - measured[static_cast<std::size_t>(b)]).norm() -
          (def.markers_mm[ia] - def.markers_mm[ib]).norm());
      cd.distance_error_mm[ia] = std::max(cd.distance_error_mm[ia], e);
      cd.distance_error_mm[ib] = std::max(cd.distance_error_mm[ib], e);
    }
  cd.history.push_back(bits);
  while (cd.history.size() > kHistoryFrames) cd.history.pop_front();
  cd.valid = k >= 3;
  cd.slipped = false;
  if (!cd.valid) return;
  const RigidFit fit = fitRigid(std::span(model.data(), static_cast<std::size_t>(k)),
                                std::span(measured.data(), static_cast<std::size_t>(k)));
  cd.rms_mm = fit.rms_mm;
  cd.ill_conditioned = fit.ill_conditioned;
  cd.frame = fit.R;
  cd.origin_mm = fit.t;
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d predicted = fit.R * model[static_cast<std::size_t>(j)] + fit.t;
    const int marker = which[static_cast<std::size_t>(j)];
    for (auto& md : markers_)
      if (md.carrier == c && md.marker == marker)
        md.residual_mm = (md.position_mm - predicted).norm();
  }
  cd.slipped = slipped(c, fit.rms_mm);
}

// A slip: a residual jump well above the carrier's recent level (the median of its last 30
// unslipped frames, once it has 10); an unslipped residual joins the recent ones.
bool ExamSession::slipped(int c, double rms_mm) {
  auto& recent = residual_recent_[static_cast<std::size_t>(c)];
  std::array<double, 30> sorted = recent;
  const auto end =
      std::remove_if(sorted.begin(), sorted.end(), [](double v) { return std::isnan(v); });
  const auto count = end - sorted.begin();
  bool slip = false;
  if (count >= 10) {
    std::nth_element(sorted.begin(), sorted.begin() + count / 2, end);
    const double median = sorted[static_cast<std::size_t>(count / 2)];
    slip = rms_mm > std::max(0.6, 4.0 * median);
  }
  if (!slip) {
    int& head = residual_head_[static_cast<std::size_t>(c)];
    recent[static_cast<std::size_t>(head)] = rms_mm;
    head = (head + 1) % static_cast<int>(recent.size());
  }
  return slip;
}

}  // namespace romscope::app
