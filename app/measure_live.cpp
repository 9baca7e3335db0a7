#include "app/measure_live.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

#include "app/measure_exam.h"
#include "core/calibration/calibration_error.h"
#include "core/io/angle_text.h"

namespace romscope::app {

void LiveStatus::show(const std::string& line) {
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  shown_ = true;
}

void LiveStatus::message(const std::string& text) {
  if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "romscope measure: %s\n", text.c_str());
  shown_ = false;
}

void LiveStatus::end() {
  if (tty_ && shown_) std::fprintf(stderr, "\n");
}

MeasureLoop::MeasureLoop(LiveSession& session, MeasureLoopSetup setup)
    : session_(session),
      run_(*session.exam()),
      observer_(*session.observer()),
      setup_(std::move(setup)),
      csv_(setup_.out,
           run_.pipeline().config().preset ? &*run_.pipeline().config().preset : nullptr,
           run_.pipeline().config().proximal.has_value()),
      status_(isatty(STDERR_FILENO) != 0),
      two_carrier_(run_.pipeline().config().proximal.has_value()) {
  csv_.writeHeader();
}

LiveSessionHooks MeasureLoop::hooks() {
  LiveSessionHooks h;
  h.event = [this](const AcquisitionEvent& e) { onEvent(e); };
  h.first_frame = [this](const TrackerFrame& f) { onFirstFrame(f); };
  h.frame = [this](const TrackerFrame& f) { onFrame(f); };
  h.tick = [this] { onTick(); };
  return h;
}

void MeasureLoop::onEvent(const AcquisitionEvent& event) {
  switch (event.kind) {
    case AcquisitionEvent::Kind::Connected:
      status_.message("tracking: " + event.text);
      break;
    case AcquisitionEvent::Kind::Lost:
      status_.message("link lost (" + event.text + "); reconnecting");
      break;
    case AcquisitionEvent::Kind::Error:
      status_.message(event.text);
      break;
    case AcquisitionEvent::Kind::Finished:
      break;
  }
}

void MeasureLoop::onFirstFrame(const TrackerFrame& frame) {
  rate_t_ = frame.host_time_ns;
  started_at_ = runStartedAt(setup_.options->device);  // a replay: the recording's own date
  if (run_.phase() == ExamPhase::NeedsNeutral) {
    run_.captureNeutral();
  } else {
    status_.message(setup_.zero_text + ": no neutral capture, reading at once");
    beginTrial();
  }
}

// One frame through the pipeline into the stream and the CSV.
void MeasureLoop::process(const TrackerFrame& f) {
  observer_.observe(f, &obs_);
  const double t = session_.timeOf(f);
  const AngleFrame& a = run_.process(obs_[0], two_carrier_ ? &obs_[1] : nullptr, f.device_frame, t);
  checkCalibrationFit(a, f);
  if (setup_.stream) setup_.stream->frame(f, run_.pipeline(), obs_, a);
  csv_.writeRow(f.device_frame, t, a);
  ++rows_;
  valid_ += a.valid ? 1 : 0;
}

// A calibration made for other carriers is refused before its angles are written as calibrated.
void MeasureLoop::checkCalibrationFit(const AngleFrame& a, const TrackerFrame& f) {
  if (!setup_.calibration_fit) return;
  setup_.calibration_fit->add(a, f.stray_count);
  if (const auto misfit = setup_.calibration_fit->misfit())
    throw CalibrationError(setup_.options->calibration_path.value_or("--calibration") + ": " +
                           calibrationMisfitText(*misfit));
  if (setup_.calibration_fit->decided()) setup_.calibration_fit.reset();
}

// the neutral is ready: the trial starts and the frames held back are written
void MeasureLoop::beginTrial() {
  TrialSpec spec = setup_.trial;
  spec.started_at = started_at_;
  run_.startTrial(spec);
  observer_.reset();
  for (const auto& nf : neutral_frames_) process(nf);
  neutral_frames_.clear();
}

void MeasureLoop::onFrame(const TrackerFrame& f) {
  last_markers_ = f.stray_count;
  last_host_ns_ = f.host_time_ns;
  ++rate_n_;
  if (run_.phase() != ExamPhase::CapturingNeutral) {
    process(f);
    return;
  }
  observer_.observe(f, &obs_);
  const AngleFrame& a =
      run_.process(obs_[0], two_carrier_ ? &obs_[1] : nullptr, f.device_frame, session_.timeOf(f));
  if (setup_.stream) setup_.stream->frame(f, run_.pipeline(), obs_, a);  // no angles yet: a STATUS
  neutral_frames_.push_back(f);
  if (run_.phase() != ExamPhase::Ready) return;
  const auto& neutral = run_.pipeline();
  status_.message("neutral pose from " + std::to_string(neutral.neutralFrames()) +
                  " still frames, stillness " +
                  std::to_string(neutral.neutralDistal().stillness_deg).substr(0, 5) + "°");
  beginTrial();
}

void MeasureLoop::updateRate() {
  if (rate_n_ <= 1 || !session_.tracked()) return;
  const double span = static_cast<double>(last_host_ns_ - rate_t_) * 1e-9;
  if (span <= 0.5) return;
  rate_ = static_cast<double>(rate_n_ - 1) / span;
  rate_t_ = last_host_ns_;
  rate_n_ = 1;
}

// twice a second: the rows reach the file (a crash or SIGKILL loses at most that much) and the
// status line is redrawn
void MeasureLoop::onTick() {
  if (csv_ok_ && !csv_.flush()) {
    csv_ok_ = false;
    status_.message("cannot write " + setup_.options->output + ": " + std::strerror(errno) +
                    "; the exam goes on");
  }
  updateRate();
  status_.show(statusLine() + (setup_.stream ? setup_.stream->statusText() : ""));
}

std::string MeasureLoop::statusLine() const {
  const AcquisitionThread& acquisition = session_.acquisition();
  const AcquisitionCounters c = acquisition.counters();
  std::string angles_text;
  if (run_.phase() == ExamPhase::NeedsNeutral || run_.phase() == ExamPhase::CapturingNeutral) {
    char a[96];
    std::snprintf(a, sizeof a, "neutral: hold still… %3.0f%% (motion %.1f°)",
                  100 * run_.neutralProgress(), run_.neutralMotionDeg());
    angles_text = a;
  } else if (run_.last().valid) {
    for (int k = 0; k < 3; ++k) {
      const auto& ext = run_.trialExtents()[static_cast<std::size_t>(k)].extent;
      // " -12.3° [-15, +2]": the trial's extent signed as shown, "+0" for a minimum of -0.2
      angles_text += " " + signedNumberText(run_.last().clinical_deg[k], 1, 7) + "° [" +
                     signedNumberText(ext.empty() ? 0.0 : ext.min_deg, 0) + ", " +
                     signedNumberText(ext.empty() ? 0.0 : ext.max_deg, 0) + "]";
    }
  } else {
    angles_text = "carrier not visible";
  }
  char line[512];
  std::snprintf(
      line, sizeof line, "%s %4.1f Hz  markers %2d  %s | crc %llu to %llu drop %llu rc %llu",
      stateName(acquisition.state()), rate_, last_markers_, angles_text.c_str(),
      static_cast<unsigned long long>(c.crc_errors), static_cast<unsigned long long>(c.timeouts),
      static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.reconnects));
  return line;
}

bool MeasureLoop::finish() {
  // no neutral ever came: the frames held back are still rows (invalid, reason no_neutral)
  if (run_.phase() == ExamPhase::CapturingNeutral) {
    observer_.reset();
    for (const auto& nf : neutral_frames_) {
      observer_.observe(nf, &obs_);
      const AngleFrame a = run_.pipeline().process(obs_[0], two_carrier_ ? &obs_[1] : nullptr,
                                                   nf.device_frame, session_.timeOf(nf));
      csv_.writeRow(nf.device_frame, session_.timeOf(nf), a);
      ++rows_;
    }
  }
  status_.end();
  if (!csv_.flush() || !csv_ok_) {  // the exam is still saved
    std::fprintf(stderr, "romscope measure: %s: write failed: %s\n", setup_.options->output.c_str(),
                 std::strerror(errno));
    csv_ok_ = false;
  }
  const AcquisitionCounters c = session_.acquisition().counters();
  std::fprintf(
      stderr,
      "romscope measure: %ld frames written, %ld valid; %llu received, %llu dropped, %llu CRC "
      "errors, %llu timeouts, %llu reconnects\n",
      rows_, valid_, static_cast<unsigned long long>(c.frames),
      static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.crc_errors),
      static_cast<unsigned long long>(c.timeouts), static_cast<unsigned long long>(c.reconnects));
  if (setup_.stream)
    std::fprintf(stderr, "romscope measure: %s\n", setup_.stream->summary().c_str());
  return csv_ok_;
}

}  // namespace romscope::app
