#include "app/analyze_setup.h"

#include <algorithm>
#include <cmath>

#include "app/calibrated_setup.h"
#include "core/calibration/calibration_error.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"

namespace romscope::app {
namespace {

constexpr double kDefaultGateMm = 2.0;

// Without a layout the carrier is the marker layout averaged over the neutral window.
CarrierDefinition layoutFromWindow(const TrcData& trc, const std::string& name,
                                   const std::vector<std::size_t>& cols, std::size_t frames,
                                   const std::string& source) {
  CarrierDefinition def{name, {}};
  for (std::size_t i = 0; i < cols.size(); ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t f = 0; f < frames; ++f)
      if (trc.present(f, cols[i])) {
        const double* p = trc.marker(f, cols[i]);
        sum += Eigen::Vector3d(p[0], p[1], p[2]);
        ++n;
      }
    if (n == 0)
      throw InputError(
          source,
          "marker " + trc.labels[cols[i]] + " is never visible in the neutral window (frames 1–" +
              std::to_string(frames) +
              "), so the carrier layout cannot be taken from it; give --carriers FILE.json");
    def.markers_mm.push_back(sum / n);
  }
  if (!carrierFrame(def.markers_mm))
    throw InputError(source, "the first three markers of carrier \"" + name +
                                 "\" are collinear in the neutral window");
  return def;
}

AnalyzeSetup calibratedSetup(const AnalyzeOptions& o, const TrcData& trc, const AngleChoice& a) {
  if (!a.preset) throw UsageError("--calibration needs --joint and --side");
  if (!o.distal.empty() || o.proximal)
    throw UsageError(
        "with --calibration the carriers come from the calibration for --joint; "
        "leave out --distal and --proximal");
  if (o.carriers_path)
    throw UsageError("--calibration carries its own marker set: leave out --markerset");
  if (o.neutral_from) throw UsageError("--neutral-from is for analyses without --calibration");
  const CalibratedCarriers cc =
      loadCalibratedCarriers(*o.calibration_path, *a.preset, o.zero, o.max_residual_mm);
  AnalyzeSetup s;
  s.config = cc.config;
  s.config.solver = FitSolver::ClosedForm;
  MarkerSetCarrier d{cc.config.distal, cc.distal_labels, {}, {}};
  MarkerSetCarrier p{*cc.config.proximal, cc.proximal_labels, {}, {}};
  s.distal_cols = carrierColumns(trc, d, o.trc_path);
  s.proximal_cols = carrierColumns(trc, p, o.trc_path);
  s.calibrated_neutral = cc.static_neutral;
  s.description = cc.description;
  return s;
}

// --distal/--proximal by name, or by the preset's segments from a marker set.
std::pair<MarkerSetCarrier, std::optional<MarkerSetCarrier>> chooseCarriers(
    const AnalyzeOptions& o, const std::optional<MarkerSet>& set, const AngleChoice& a) {
  const auto byName = [&](const std::string& name) {
    if (!set) return MarkerSetCarrier{{name, {}}, {}, {}, {}};
    const MarkerSetCarrier* c = set->find(name);
    if (!c) throw InputError(*o.carriers_path, "no carrier named \"" + name + "\"");
    return *c;
  };
  if (!o.distal.empty()) {
    std::optional<MarkerSetCarrier> prox;
    if (o.proximal) prox = byName(*o.proximal);
    return {byName(o.distal), prox};
  }
  if (!set || !a.preset)
    throw UsageError(
        "--distal is required (or --joint with a marker set whose carriers name "
        "their segments, or --calibration)");
  const auto seg = [&](const std::string& name) {
    const MarkerSetCarrier* c = set->forJointSegment(name, a.preset->side);
    if (!c) {
      const bool bilateral = segmentIsBilateral(parseSegment(name).value());
      throw InputError(*o.carriers_path,
                       "no carrier on the " +
                           (bilateral ? std::string(sideName(a.preset->side)) + " " : "") + name +
                           " for the " + a.preset->name);
    }
    return *c;
  };
  std::optional<MarkerSetCarrier> prox;
  if (a.preset->mode == AngleMode::Isb) prox = seg(a.preset->proximal_segment);
  return {seg(a.preset->distal_segment), prox};
}

}  // namespace

CarrierObservation observe(const TrcData& trc, std::size_t frame,
                           const std::vector<std::size_t>& cols) {
  CarrierObservation obs;
  obs.count = static_cast<int>(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    obs.visible[i] = trc.present(frame, cols[i]);
    if (obs.visible[i]) {
      const double* p = trc.marker(frame, cols[i]);
      obs.position_mm[i] = {p[0], p[1], p[2]};
    }
  }
  return obs;
}

AnalyzeSetup setupAnalyze(const AnalyzeOptions& o, const TrcData& trc, const AngleChoice& a) {
  if (o.calibration_path) return calibratedSetup(o, trc, a);
  if (o.zero != "anatomical") throw UsageError("--zero static needs --calibration");
  std::optional<MarkerSet> set;
  if (o.carriers_path) set = loadMarkerSet(*o.carriers_path);
  auto [distal, proximal] = chooseCarriers(o, set, a);
  if (proximal && proximal->def.name == distal.def.name)
    throw UsageError("--proximal and --distal name the same carrier");
  AnalyzeSetup s;
  s.config.sequence = a.sequence;
  s.config.preset = a.preset;
  s.config.gate = FrameGate{o.max_residual_mm.value_or(kDefaultGateMm),
                            2.0 * o.max_residual_mm.value_or(kDefaultGateMm)};
  s.distal_cols = carrierColumns(trc, distal, o.trc_path);
  if (proximal) s.proximal_cols = carrierColumns(trc, *proximal, o.trc_path);

  // the neutral window: the first frames of the motion, or the whole static trial
  const TrcData* neutral = &trc;
  std::string neutral_source = o.trc_path;
  if (o.neutral_from) {
    s.static_trial = readMarkerFile(*o.neutral_from);
    neutral = &*s.static_trial;
    neutral_source = *o.neutral_from;
    if (neutral->frameCount() == 0) throw InputError(neutral_source, "has no data rows");
    s.static_distal_cols = carrierColumns(*neutral, distal, neutral_source);
    if (proximal) s.static_proximal_cols = carrierColumns(*neutral, *proximal, neutral_source);
    s.neutral_frames = neutral->frameCount();
  } else {
    s.neutral_frames = o.neutral_frames ? static_cast<std::size_t>(*o.neutral_frames)
                                        : static_cast<std::size_t>(std::lround(trc.data_rate_hz));
    if (o.neutral_frames && s.neutral_frames > trc.frameCount())
      throw InputError(o.trc_path, "--neutral-frames " + std::to_string(s.neutral_frames) +
                                       " is longer than the data (" +
                                       std::to_string(trc.frameCount()) + " frames)");
    s.neutral_frames = std::clamp<std::size_t>(s.neutral_frames, 1, trc.frameCount());
  }
  const auto& dcols = o.neutral_from ? s.static_distal_cols : s.distal_cols;
  const auto& pcols = o.neutral_from ? s.static_proximal_cols : s.proximal_cols;
  s.config.distal = distal.hasLayout() ? distal.def
                                       : layoutFromWindow(*neutral, distal.def.name, dcols,
                                                          s.neutral_frames, neutral_source);
  if (proximal)
    s.config.proximal = proximal->hasLayout()
                            ? proximal->def
                            : layoutFromWindow(*neutral, proximal->def.name, pcols,
                                               s.neutral_frames, neutral_source);
  s.description = o.neutral_from
                      ? "neutral and layout from " + *o.neutral_from
                      : "neutral from the first " + std::to_string(s.neutral_frames) + " frames";
  return s;
}

}  // namespace romscope::app
