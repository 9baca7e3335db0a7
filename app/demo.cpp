// romscope demo: a simulated exam (core/sim) analysed live through the same labeling and exam
// model (core/exam) a tracker feeds: the neutral under the one stillness rule, then one trial of
// every direction, printed as a table and ending with the ROM summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/commands.h"
#include "core/exam/exam_run.h"
#include "core/io/angle_text.h"
#include "core/sim/exam_model.h"
#include "core/tracking/labeling.h"

namespace romscope::app {
namespace {

struct Truth {
  long frames = 0, valid = 0;
  double worst_error = 0, worst_sigma = 0;  // largest difference from the simulator's truth
};

std::string reached(const Direction& d, const Measurement& m) {
  const double normal = d.normal_deg;
  if (m.confined) return "confined to the other side of neutral";
  if (!(normal > 0)) return "";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f %% of normal %s", 100.0 * m.rom_deg / normal,
                d.name.c_str());
  return buf;
}

void printSummary(const ExamRun& run, const std::vector<Measurement>& ms, const Truth& t) {
  const JointPreset& preset = run.preset();
  std::printf("\nROM summary, %s (%s, two carriers, %ld of %ld frames valid)\n",
              preset.name.c_str(), run.pipeline().sequence().name().c_str(), t.valid, t.frames);
  std::printf("  %-26s %8s %8s   %-18s %8s %7s %8s   %s\n", "angle", "min", "max", "direction",
              "ROM", "SD", "normal", "reached");
  int shown = -1;
  for (const Measurement& m : ms) {
    const Direction d = findDirection(preset, m.direction).value();
    const ClinicalAngle& a = preset.angles[static_cast<std::size_t>(d.angle)];
    const double normal = d.normal_deg;
    if (d.angle != shown)
      std::printf("  %-26s %s° %s°", a.name.c_str(), numberText(m.min_deg, 1, 7).c_str(),
                  numberText(m.max_deg, 1, 7).c_str());
    else
      std::printf("  %-26s %8s %8s", "", "", "");
    shown = d.angle;
    std::printf("   %-18s %7.1f°  ±%4.2f %7.0f°   %s\n", d.name.c_str(), m.rom_deg, m.sd_deg,
                normal, reached(d, m).c_str());
  }
  std::printf(
      "  largest difference from the simulator's ground truth: %.2f° (%.1f × the predicted SD of "
      "that frame)\n",
      t.worst_error, t.worst_sigma);
}

void printRow(const SimFrame& frame, const AngleFrame& a, const ExamConfig& exam) {
  std::printf("  %5.2fs  %d+%d/%d+%d ", frame.time_s, a.visible_proximal, a.visible_distal,
              static_cast<int>(exam.proximal.markers_mm.size()),
              static_cast<int>(exam.distal.markers_mm.size()));
  for (int k = 0; k < 3; ++k) {
    if (a.valid)
      std::printf("  %s° ±%-5.2f     ", signedNumberText(a.clinical_deg[k], 1, 9).c_str(),
                  a.sd_deg[k]);
    else
      std::printf("  %22s", "—");
  }
  std::printf("  %.2f mm%s\n", std::max(a.residual_distal_mm, a.residual_proximal_mm),
              a.valid ? "" : "  (a carrier has fewer than 3 markers)");
  std::fflush(stdout);
}

void compareTruth(const SimFrame& frame, const AngleFrame& a, Truth* t) {
  ++t->frames;
  if (!a.valid) return;
  ++t->valid;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(a.sd_deg[k])) continue;
    const double err = std::abs(a.clinical_deg[k] - frame.truth_clinical_deg[k]);
    t->worst_error = std::max(t->worst_error, err);
    t->worst_sigma = std::max(t->worst_sigma, err / a.sd_deg[k]);
  }
}

}  // namespace

int runDemo(const DemoOptions& o) {
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint || !side)
    throw UsageError("unknown joint \"" + o.joint + "\" or side \"" + o.side + "\"");
  ExamConfig exam;
  exam.joint = *joint;
  exam.side = *side;
  exam.seed = o.seed;
  ExamSimulator sim(exam);
  PipelineConfig config;
  config.preset = jointPreset(*joint, *side);
  config.proximal = exam.proximal;
  config.distal = exam.distal;
  ExamRun run(config);
  StrayLabeler labeler({exam.proximal, exam.distal});

  std::printf(
      "romscope demo: simulated %s exam, %.0f s at %.0f Hz, two carriers, 0.25 mm marker noise\n",
      run.preset().name.c_str(), sim.duration_s(), exam.rate_hz);
  std::printf(
      "(the neutral pose: the first %.1f s held within %.1f°; the subject holds %.1f s)\n\n",
      run.stillnessRule().window_s, run.stillnessRule().limit_deg, exam.neutral_hold_s);
  std::printf("  %6s  %-8s", "time", "markers");
  for (const auto& a : run.preset().angles) std::printf("  %22s", a.name.c_str());
  std::printf("  %s\n", "residual");

  const auto start = std::chrono::steady_clock::now();
  const long print_every = std::max(1L, std::lround(exam.rate_hz / o.print_hz));
  SimFrame frame;
  Truth truth;
  run.captureNeutral();
  while (sim.next(&frame)) {
    if (o.speed > 0)
      std::this_thread::sleep_until(start + std::chrono::duration<double>(frame.time_s / o.speed));
    const std::span<const Eigen::Vector3d> strays(frame.strays.data(),
                                                  static_cast<std::size_t>(frame.stray_count));
    const LabelingResult labels = labeler.label(strays);
    const CarrierObservation prox = labeler.observation(labels, 0, strays);
    const CarrierObservation dist = labeler.observation(labels, 1, strays);
    const bool trial = run.trialRunning();
    const AngleFrame& a = run.process(dist, &prox, frame.frame, frame.time_s);
    if (!trial) {
      // the neutral completed on this frame: the trial of every direction starts with the next
      TrialSpec spec;
      spec.side = *side;
      if (run.phase() == ExamPhase::Ready && run.startTrial(spec))
        std::printf("  %5.2fs  neutral pose ready (%d frames, stillness %.2f°)\n", frame.time_s,
                    run.pipeline().neutralFrames(), run.pipeline().neutralDistal().stillness_deg);
      continue;
    }
    compareTruth(frame, a, &truth);
    if (frame.frame % print_every == 0) printRow(frame, a, exam);
  }
  if (!run.trialRunning())
    throw Error(ErrorKind::Input, "the subject never held still for the neutral pose");
  printSummary(run, run.stopTrial(), truth);
  return kExitOk;
}

}  // namespace romscope::app
