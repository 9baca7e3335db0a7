#include "core/exam/exam_run.h"

#include <algorithm>
#include <cmath>

#include "core/io/input_error.h"
#include "core/io/utc_time.h"

namespace romscope {
namespace {

void widen(TrialExtent* t, double v, double sd, long frame_number, double time_s) {
  RomExtent& e = t->extent;
  if (e.empty() || v < e.min_deg) {
    e.min_deg = v, e.min_frame = frame_number, e.min_time_s = time_s;
    t->sd_at_min_deg = sd;
  }
  if (e.max_frame < 0 || v > e.max_deg) {
    e.max_deg = v, e.max_frame = frame_number, e.max_time_s = time_s;
    t->sd_at_max_deg = sd;
  }
}

// The SD of a direction's reading: that of the extreme it is read at.
double readingSd(const Direction& d, const TrialExtent& t) {
  return d.sign > 0 || d.plane_angle >= 0 ? t.sd_at_max_deg : t.sd_at_min_deg;
}

}  // namespace

std::string_view examPhaseName(ExamPhase phase) {
  switch (phase) {
    case ExamPhase::NeedsNeutral:
      return "needs_neutral";
    case ExamPhase::CapturingNeutral:
      return "capturing_neutral";
    case ExamPhase::Ready:
      return "ready";
    case ExamPhase::Trial:
      return "trial";
  }
  return "";
}

ExamRun::ExamRun(PipelineConfig config, StillnessRule rule)
    : pipeline_(std::make_unique<MeasurementPipeline>(std::move(config))), window_(rule) {
  if (pipeline_->config().preset) {
    directions_ = jointDirections(*pipeline_->config().preset);
    joint_ = pipeline_->config().preset->joint;
  }
  if (!pipeline_->needsNeutral()) phase_ = ExamPhase::Ready;
}

double ExamRun::neutralProgress() const {
  switch (phase_) {
    case ExamPhase::NeedsNeutral:
      return 0.0;
    case ExamPhase::CapturingNeutral:
      return window_.progress(time_s_);
    case ExamPhase::Ready:
    case ExamPhase::Trial:
      return 1.0;
  }
  return 0.0;
}

void ExamRun::captureNeutral() {
  if (!pipeline_->needsNeutral()) return;  // the anatomical zero: nothing to capture
  phase_ = ExamPhase::CapturingNeutral;    // a running trial is dropped
  window_.reset();
  pipeline_->beginNeutral();
}

void ExamRun::setNeutral(const CarrierObservation& distal, const CarrierObservation* proximal) {
  pipeline_->beginNeutral();
  pipeline_->addNeutral(distal, proximal);
  window_.reset();
  if (pipeline_->finishNeutral())
    phase_ = ExamPhase::Ready;
  else if (!pipeline_->hasNeutral())
    phase_ = ExamPhase::NeedsNeutral;
}

void ExamRun::feedNeutral(const CarrierObservation& distal, const CarrierObservation* proximal,
                          double time_s) {
  const bool two = pipeline_->twoCarrier();
  const CarrierPose d = pipeline_->solveDistal(distal);
  const CarrierPose p = two && proximal ? pipeline_->solveProximal(*proximal) : CarrierPose{};
  if (!d.valid || (two && !p.valid)) return;
  // the stillness of what the neutral stands for: the joint (two carriers) or the carrier
  const Eigen::Matrix3d still = two ? Eigen::Matrix3d(p.frame.transpose() * d.frame) : d.frame;
  const StillnessWindow::Step step = window_.add(still, time_s);
  if (step == StillnessWindow::Step::Started || step == StillnessWindow::Step::Restarted)
    pipeline_->beginNeutral();
  pipeline_->addNeutral(distal, two ? proximal : nullptr);
  if (step == StillnessWindow::Step::Complete && pipeline_->finishNeutral())
    phase_ = ExamPhase::Ready;
}

const AngleFrame& ExamRun::process(const CarrierObservation& distal,
                                   const CarrierObservation* proximal, long frame_number,
                                   double time_s) {
  time_s_ = time_s;
  ++frames_seen_;
  if (phase_ == ExamPhase::CapturingNeutral) feedNeutral(distal, proximal, time_s);
  last_ = pipeline_->process(distal, proximal, frame_number, time_s);
  // still capturing: read against the neutral being replaced, so not a reading
  if (phase_ == ExamPhase::CapturingNeutral && last_.valid) {
    last_.valid = false;
    last_.reason = InvalidReason::NoNeutral;
  }
  if (phase_ == ExamPhase::Trial) addToTrial(last_, frame_number, time_s);
  return last_;
}

void ExamRun::addToTrial(const AngleFrame& frame, long frame_number, double time_s) {
  if (trial_frames_ == 0 && !trial_clock_) trial_start_s_ = time_s;
  trial_clock_ = true;
  ++trial_frames_;
  trial_end_s_ = time_s;
  trace_.add(time_s - trial_start_s_,
             {frame.clinical_deg[0], frame.clinical_deg[1], frame.clinical_deg[2]}, frame.valid);
  if (!frame.valid) return;
  ++trial_valid_;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto ki = static_cast<Eigen::Index>(k);
    const double v = frame.clinical_deg[ki];
    if (std::isfinite(v)) widen(&extents_[k], v, frame.sd_deg[ki], frame_number, time_s);
  }
  for (std::size_t i = 0; i < trial_.directions.size(); ++i) {
    const Direction& d = trial_.directions[i];
    if (d.plane_angle < 0 || !d.inPlane(frame.clinical_deg[d.plane_angle])) continue;
    const double v = frame.clinical_deg[d.angle];
    if (std::isfinite(v)) widen(&plane_extents_[i], v, frame.sd_deg[d.angle], frame_number, time_s);
  }
}

bool ExamRun::startTrial(TrialSpec spec) {
  if (phase_ != ExamPhase::Ready) return false;
  for (const Direction& d : spec.directions)
    if (d.angle < 0 || d.angle > 2 || d.plane_angle < -1 || d.plane_angle > 2)
      throw InputError("trial direction \"" + d.slug + "\"",
                       "reads angle " + std::to_string(d.angle) + " in plane angle " +
                           std::to_string(d.plane_angle) +
                           "; a joint has angles 0, 1 and 2 (plane angle -1: any plane)");
  if (spec.directions.empty()) spec.directions = directions_;
  if (spec.started_at.empty()) spec.started_at = utcNowIso8601();
  trial_ = std::move(spec);
  trace_.reset(trial_.side, trial_.mode, trial_.started_at);
  extents_ = {};
  plane_extents_.assign(trial_.directions.size(), TrialExtent{});
  trial_frames_ = trial_valid_ = 0;
  // a trial started between frames runs from the last one; before any frame, from its first
  trial_clock_ = frames_seen_ > 0;
  trial_start_s_ = trial_end_s_ = time_s_;
  phase_ = ExamPhase::Trial;
  return true;
}

std::vector<Measurement> ExamRun::stopTrial() {
  if (phase_ != ExamPhase::Trial) return {};
  phase_ = ExamPhase::Ready;
  std::vector<Measurement> out;
  for (std::size_t i = 0; i < trial_.directions.size(); ++i) {
    const Direction& d = trial_.directions[i];
    const TrialExtent& t =
        d.plane_angle >= 0 ? plane_extents_[i] : extents_[static_cast<std::size_t>(d.angle)];
    Measurement m;
    m.side = trial_.side;
    m.direction = d.slug;
    m.mode = trial_.mode;
    if (!t.extent.empty()) {
      m.min_deg = t.extent.min_deg;
      m.max_deg = t.extent.max_deg;
      const DirectionReading reading = directionReading(joint_, d, m.min_deg, m.max_deg);
      m.rom_deg = reading.deg;
      m.confined = reading.confined;
      m.sd_deg = readingSd(d, t);
    }
    if (const auto it = trial_.muscle.find(d.slug); it != trial_.muscle.end())
      m.muscle = it->second;
    m.frames = trial_frames_;
    m.valid_fraction = trial_frames_ > 0
                           ? static_cast<double>(trial_valid_) / static_cast<double>(trial_frames_)
                           : 0.0;
    m.started_at = trial_.started_at;
    m.duration_s = std::max(0.0, trial_end_s_ - trial_start_s_);
    out.push_back(std::move(m));
  }
  return out;
}

void appendTrial(std::vector<Measurement>* exam, std::vector<Measurement> trial) {
  for (Measurement& m : trial) {
    int last = 0;
    for (const Measurement& e : *exam)
      if (e.side == m.side && e.direction == m.direction && e.mode == m.mode)
        last = std::max(last, e.trial);
    m.trial = last + 1;
    exam->push_back(std::move(m));
  }
}

void appendTrial(std::vector<Measurement>* measurements, std::vector<TrialTrace>* traces,
                 std::vector<Measurement> trial, const TrialTrace& trace) {
  if (trial.empty()) return;
  appendTrial(measurements, std::move(trial));
  traces->push_back(trace);
}

}  // namespace romscope
