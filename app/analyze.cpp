// romscope analyze: joint angles from a labeled TRC file through the measurement pipeline, every
// frame on every core and the rows in order (core/measure/angle_batch.h).
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/analyze_setup.h"
#include "app/angle_choice.h"
#include "app/batch_memory.h"
#include "app/commands.h"
#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"
#include "core/io/angle_text.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"
#include "core/io/output_file.h"
#include "core/io/trc.h"
#include "core/measure/angle_batch.h"
#include "core/measure/angle_csv.h"
#include "core/measure/pipeline.h"
#include "core/measure/trial_setup.h"
#include "core/tracking/labeling.h"
#include "core/tracking/marker_noise.h"

namespace romscope::app {
namespace {

void printRom(const MeasurementPipeline& pipeline, const JointPreset* preset) {
  const auto& ext = pipeline.rom().extents();
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string label = preset ? preset->angles[k].name : "angle" + std::to_string(k + 1);
    if (ext[k].empty()) {
      std::fprintf(stderr, "  %-28s no valid frames\n", label.c_str());
      continue;
    }
    // the extremes as a person reads them: a minimum of -0.001 is "0.00", not "-0.00"
    std::fprintf(
        stderr, "  %-28s min %s° (frame %ld, %.2f s)   max %s° (frame %ld, %.2f s)   range %.2f°\n",
        label.c_str(), numberText(ext[k].min_deg, 2, 8).c_str(), ext[k].min_frame,
        ext[k].min_time_s, numberText(ext[k].max_deg, 2, 8).c_str(), ext[k].max_frame,
        ext[k].max_time_s, ext[k].range_deg());
  }
}

// Feeds the neutral window (or the calibration's static pose) to the pipeline.
void captureNeutral(MeasurementPipeline& pipeline, const AnalyzeSetup& s, const TrcData& trc,
                    const std::string& src) {
  if (!pipeline.needsNeutral() && !s.calibrated_neutral) return;
  pipeline.beginNeutral();
  if (s.calibrated_neutral) {
    pipeline.addNeutral(s.calibrated_neutral->first, &s.calibrated_neutral->second);
  } else {
    const TrcData& n = s.static_trial ? *s.static_trial : trc;
    const auto& dc = s.trial.neutral_distal_cols;
    const auto& pc = s.trial.neutral_proximal_cols;
    for (std::size_t f = 0; f < s.trial.neutral_frames; ++f) {
      const auto d = observeCarrier(n, f, dc);
      if (pipeline.twoCarrier()) {
        const auto p = observeCarrier(n, f, pc);
        pipeline.addNeutral(d, &p);
      } else {
        pipeline.addNeutral(d);
      }
    }
  }
  if (!pipeline.finishNeutral())
    throw InputError(src, "no frame of the neutral window (frames 1–" +
                              std::to_string(s.trial.neutral_frames) +
                              ") shows 3 or more markers of every carrier");
}

void printSummary(const MeasurementPipeline& pipeline, const AnalyzeSetup& setup,
                  const TrcData& trc, const std::string& src, long valid,
                  const std::array<long, 7>& reasons) {
  const auto& preset = pipeline.config().preset;
  std::fprintf(stderr, "romscope analyze: %s: %zu frames, %ld valid (%.1f %%), sequence %s%s%s\n",
               src.c_str(), trc.frameCount(), valid, 100.0 * valid / trc.frameCount(),
               pipeline.sequence().name().c_str(), preset ? ", " : "",
               preset ? preset->name.c_str() : "");
  std::fprintf(stderr, "  %s\n", setup.trial.description.c_str());
  for (const auto& g : setup.trial.gate_notes) std::fprintf(stderr, "  %s\n", g.c_str());
  if (trc.zero_gaps)
    std::fprintf(stderr, "  %zu marker samples written as 0 0 0 read as gaps\n", trc.zero_gaps);
  std::string invalid;
  for (std::size_t r = 1; r < reasons.size(); ++r)
    if (reasons[r])
      invalid += (invalid.empty() ? "" : ", ") + std::to_string(reasons[r]) + " " +
                 invalidReasonName(static_cast<InvalidReason>(r));
  if (!invalid.empty()) std::fprintf(stderr, "  flagged frames: %s\n", invalid.c_str());
  if (pipeline.needsNeutral()) {
    const NeutralPose& n = pipeline.neutralDistal();
    std::fprintf(stderr, "  neutral: %d frames, stillness %.3f°\n", n.frames, n.stillness_deg);
    if (n.stillness_deg > kStillNeutralDeg)
      std::fprintf(stderr, "  hint: %s\n", movingNeutralHint(n.stillness_deg).c_str());
  }
  if (preset && !preset->note.empty()) std::fprintf(stderr, "  note: %s\n", preset->note.c_str());
  std::fprintf(stderr, "  ROM:\n");
  printRom(pipeline, preset ? &*preset : nullptr);
}

int analyze(const AnalyzeOptions& o) {
  keepFreedMemoryForReuse();
  // command-line values first: a bad value is a usage error (exit 2)
  const AngleChoice angles = chooseAngles(o.sequence, o.joint, o.side, o.mode);
  FitSolver solver = FitSolver::ClosedForm;
  if (o.solver == "gauss-newton")
    solver = FitSolver::GaussNewton;
  else if (o.solver != "closed-form")
    throw UsageError("unknown --solver \"" + o.solver + "\" (closed-form or gauss-newton)");
  if (o.neutral_frames && *o.neutral_frames < 1)
    throw UsageError("--neutral-frames must be at least 1");
  if (o.proximal && *o.proximal == o.distal)
    throw UsageError("--proximal and --distal name the same carrier");

  refuseOverwritingInput(o.output, {{o.trc_path, "the input FILE"},
                                    {o.carriers_path.value_or(""), "--carriers"},
                                    {o.calibration_path.value_or(""), "--calibration"},
                                    {o.neutral_from.value_or(""), "--neutral-from"}});
  const TrcData trc = readMarkerFile(o.trc_path, {o.allow_truncated});
  if (const std::string w = truncationWarning(trc, o.trc_path); !w.empty())
    std::fprintf(stderr, "romscope analyze: warning: %s\n", w.c_str());
  const std::string& src = o.trc_path;
  if (trc.frameCount() == 0) throw InputError(src, "has no data rows");
  AnalyzeSetup setup = setupAnalyze(o, trc, angles);
  PipelineConfig& config = setup.trial.config;
  config.solver = solver;
  config.marker_sigma_mm = MarkerNoiseSpec{o.noise_mm}.perAxisSdMm();  // --noise-mm: 3D RMS
  for (const auto* def : {&config.distal, config.proximal ? &*config.proximal : nullptr})
    if (def)
      for (const auto& w : checkCarrierDefinition(*def))
        std::fprintf(stderr, "romscope: warning: %s\n", w.c_str());

  MeasurementPipeline pipeline(config);
  captureNeutral(pipeline, setup, trc, src);

  std::FILE* out = stdout;
  std::optional<AtomicOutputFile> file;  // renamed onto the output only once it is whole
  if (o.output != "-") out = file.emplace(o.output).stream();
  const auto& preset = config.preset;
  AngleCsvWriter csv(out, preset ? &*preset : nullptr, pipeline.twoCarrier());
  csv.writeHeader();
  // every frame, in blocks on every core, written in order (core/measure/angle_batch.h)
  const AngleBatchColumns columns{&setup.trial.distal_cols,
                                  pipeline.twoCarrier() ? &setup.trial.proximal_cols : nullptr};
  AngleBatchOptions batch;
  batch.gate_from_spread = setup.trial.spread_gate_pending;  // skin clusters: gated after
  const AngleBatchTotals totals = processTrialAngles(
      pipeline, trc, columns, [&](std::string_view rows) { csv.writeRows(rows); }, batch);
  for (std::size_t k = 0; k < totals.spread_gates.size(); ++k)
    if (totals.spread_gates[k]) settleSpreadGate(setup.trial, k, *totals.spread_gates[k]);
  if (!csv.flush())
    throw InputError(o.output, std::string("write failed: ") + std::strerror(errno));
  if (file) file->commit();
  printSummary(pipeline, setup, trc, src, totals.valid, totals.reasons);
  return kExitOk;
}

}  // namespace

int runAnalyze(const AnalyzeOptions& options) {
  return analyze(options);  // errors end through the one guard (app/command_guard.h)
}

}  // namespace romscope::app
