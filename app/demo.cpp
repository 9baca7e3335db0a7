// romscope demo: a simulated exam (core/sim) analysed live through the same labeling and
// measurement pipeline a tracker feeds, printed as a table and ending with the ROM summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "app/commands.h"
#include "core/measure/pipeline.h"
#include "core/sim/exam_model.h"
#include "core/tracking/labeling.h"

namespace romscope::app {
namespace {

void printSummary(const MeasurementPipeline& pipeline, const JointPreset& preset, long frames,
                  long valid, double worst_error, double worst_sigma) {
  std::printf("\nROM summary, %s (%s, two carriers, %ld of %ld frames valid)\n",
              preset.name.c_str(), pipeline.sequence().name().c_str(), valid, frames);
  std::printf("  %-28s %10s %10s   %-26s %s\n", "motion", "min", "max", "normal (−/+)", "reached");
  const auto& ext = pipeline.rom().extents();
  for (std::size_t k = 0; k < 3; ++k) {
    const ClinicalAngle& a = preset.angles[k];
    const RomExtent& e = ext[k];
    char normal[64] = "—";
    if (a.normal.positive_deg > 0 || a.normal.negative_deg > 0)
      std::snprintf(normal, sizeof normal, "%s %.0f° / %s %.0f°", a.negative.c_str(),
                    a.normal.negative_deg, a.positive.c_str(), a.normal.positive_deg);
    char reached[96] = "";
    if (!e.empty() && a.normal.positive_deg > 0)
      std::snprintf(reached, sizeof reached, "%.0f %% of normal %s", percentOfNormal(a, e.max_deg),
                    a.positive.c_str());
    if (!e.empty() && a.normal.negative_deg > 0 && e.min_deg < 0)
      std::snprintf(reached + std::strlen(reached), sizeof reached - std::strlen(reached),
                    "%s%.0f %% of normal %s", reached[0] ? ", " : "", percentOfNormal(a, e.min_deg),
                    a.negative.c_str());
    std::printf("  %-28s %9.1f° %9.1f°   %-26s %s\n", a.name.c_str(), e.min_deg, e.max_deg, normal,
                reached);
  }
  std::printf(
      "  largest difference from the simulator's ground truth: %.2f° (%.1f × the predicted SD of "
      "that frame)\n",
      worst_error, worst_sigma);
}

}  // namespace

int runDemo(const DemoOptions& o) {
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint || !side) {
    std::fprintf(stderr, "romscope demo: unknown joint \"%s\" or side \"%s\"\n", o.joint.c_str(),
                 o.side.c_str());
    return kExitUsage;
  }
  ExamConfig exam;
  exam.joint = *joint;
  exam.side = *side;
  exam.seed = o.seed;
  ExamSimulator sim(exam);
  const JointPreset preset = jointPreset(*joint, *side);
  PipelineConfig config;
  config.preset = preset;
  config.proximal = exam.proximal;
  config.distal = exam.distal;
  MeasurementPipeline pipeline(config);
  StrayLabeler labeler({exam.proximal, exam.distal});

  std::printf(
      "romscope demo: simulated %s exam, %.0f s at %.0f Hz, two carriers, 0.25 mm marker noise\n",
      preset.name.c_str(), sim.duration_s(), exam.rate_hz);
  std::printf("(hold still for the neutral pose: the first %.1f s)\n\n", exam.neutral_hold_s);
  std::printf("  %6s  %-8s", "time", "markers");
  for (const auto& a : preset.angles) std::printf("  %22s", a.name.c_str());
  std::printf("  %s\n", "residual");

  const auto start = std::chrono::steady_clock::now();
  const long neutral_frames = std::lround(exam.neutral_hold_s * exam.rate_hz) - 6;
  const long print_every = std::max(1L, std::lround(exam.rate_hz / o.print_hz));
  SimFrame frame;
  long valid = 0;
  double worst = 0, worst_sigma = 0;
  pipeline.beginNeutral();
  while (sim.next(&frame)) {
    if (o.speed > 0)
      std::this_thread::sleep_until(start + std::chrono::duration<double>(frame.time_s / o.speed));
    const std::span<const Eigen::Vector3d> strays(frame.strays.data(),
                                                  static_cast<std::size_t>(frame.stray_count));
    const LabelingResult labels = labeler.label(strays);
    const CarrierObservation prox = labeler.observation(labels, 0, strays);
    const CarrierObservation dist = labeler.observation(labels, 1, strays);
    if (frame.frame <= neutral_frames) {
      pipeline.addNeutral(dist, &prox);
      if (frame.frame == neutral_frames) pipeline.finishNeutral();
      continue;
    }
    const AngleFrame a = pipeline.process(dist, &prox, frame.frame, frame.time_s);
    if (a.valid) {
      ++valid;
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(a.sd_deg[k])) continue;
        const double err = std::abs(a.clinical_deg[k] - frame.truth_clinical_deg[k]);
        worst = std::max(worst, err);
        worst_sigma = std::max(worst_sigma, err / a.sd_deg[k]);
      }
    }
    if (frame.frame % print_every != 0) continue;
    std::printf("  %5.2fs  %d+%d/%d+%d ", frame.time_s, a.visible_proximal, a.visible_distal,
                static_cast<int>(exam.proximal.markers_mm.size()),
                static_cast<int>(exam.distal.markers_mm.size()));
    for (int k = 0; k < 3; ++k) {
      if (a.valid)
        std::printf("  %+9.1f° ±%-5.2f     ", a.clinical_deg[k], a.sd_deg[k]);
      else
        std::printf("  %22s", "—");
    }
    std::printf("  %.2f mm%s\n", std::max(a.residual_distal_mm, a.residual_proximal_mm),
                a.valid ? "" : "  (a carrier has fewer than 3 markers)");
    std::fflush(stdout);
  }
  printSummary(pipeline, preset, sim.frameCount() - neutral_frames, valid, worst, worst_sigma);
  return kExitOk;
}

}  // namespace romscope::app
