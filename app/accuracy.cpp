// romscope accuracy: the seed paper's Table 1 protocol in simulation, with a Polaris-like error
// model, a misaligned protractor and a strapped-off carrier (core/measure/accuracy_study.h).
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/error/error.h"
#include "core/measure/accuracy_study.h"

namespace romscope::app {
namespace {

// The paper's Table 1 maxima (real device: Polaris Spectra and a digital protractor).
constexpr double kPaperMaxDeg[3] = {0.29, 0.22, 0.21};
constexpr const char* kPaperSource =
    "real device: the seed paper's Table 1 (Polaris Spectra, digital protractor)";

nlohmann::json statsJson(const ErrorStats& e) {
  return {{"mean_deg", e.mean_deg}, {"variance_deg2", e.variance_deg2}, {"max_deg", e.max_deg}};
}

nlohmann::json readingJson(const ReadingErrors& r) {
  return {{"driven", statsJson(r.driven)}, {"crosstalk", statsJson(r.crosstalk)}};
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v[0], v[1], v[2]});
}

nlohmann::json groupJson(const AccuracyGroup& g) {
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& t : g.trials)
    trials.push_back({{"target_deg", t.target_deg},
                      {"axis_offset_deg", t.axis_offset_deg},
                      {"expected_crosstalk_deg", t.expected_crosstalk_deg},
                      {"calibration_axis_error_deg", t.calibration_axis_error_deg},
                      {"frame_error_deg", vec(t.frame_error_deg)},
                      {"window_error_deg", vec(t.window_error_deg)}});
  return {{"name", g.name},
          {"motion", g.motion},
          {"angle_index", g.angle_index},
          {"calibration", calibrationName(g.calibration)},
          {"trials", static_cast<int>(g.trials.size())},
          {"single_frame", readingJson(g.single_frame)},
          {"window", readingJson(g.window)},
          {"predicted_frame_sd_deg", g.predicted_frame_sd_deg},
          {"observed_frame_sd_deg", g.observed_frame_sd_deg},
          {"max_calibration_axis_error_deg", g.max_calibration_axis_error_deg},
          {"readings", trials}};
}

nlohmann::json noiseJson(const NoiseConfig& n) {
  return {{"model", n.model == NoiseModel::White ? "white" : "polaris"},
          {"white_rms3d_mm", n.white_rms3d_mm},
          {"distortion_rms3d_mm", n.distortion_rms3d_mm},
          {"correlation_mm", n.correlation_mm},
          {"jitter_rms3d_mm", n.jitter_rms3d_mm},
          {"jitter_tau_s", n.jitter_tau_s}};
}

void printJson(const AccuracyReport& r) {
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : r.groups) groups.push_back(groupJson(g));
  const auto& c = r.config;
  const nlohmann::json out = {
      {"source", "simulation"},
      {"setup", c.setup},
      {"protocol", r.protocol},
      {"noise_model", r.noise_model},
      {"noise", noiseJson(c.noise)},
      {"rate_hz", c.rate_hz},
      {"window_s", c.window_s},
      {"seed", c.seed},
      {"carrier", c.phantom.name},
      {"carrier_markers", static_cast<int>(c.phantom.markers_mm.size())},
      {"solver", c.solver == FitSolver::GaussNewton ? "gauss_newton" : "closed_form"},
      {"max_misalignment_deg", c.max_misalignment_deg},
      {"strap_offset_deg", c.strap_offset_deg},
      {"pointer_rms3d_mm", c.pointer_rms3d_mm},
      {"calibration", calibrationName(c.calibration)},
      {"paper_max_deg", {{"source", kPaperSource}, {"A", 0.29}, {"B", 0.22}, {"C", 0.21}}},
      {"groups", groups}};
  std::printf("%s\n", out.dump(2).c_str());
}

void printTable(const AccuracyReport& r) {
  std::printf(
      "romscope accuracy: a SIMULATION of the seed paper's protractor protocol (Table 1).\n"
      "  'paper max' is a real device's figure (%s).\n",
      kPaperSource);
  std::printf("  noise model: %s\n  protocol: %s\n\n", r.noise_model.c_str(), r.protocol.c_str());
  std::printf(
      "  groups: A flexion/extension (Z, angle 1), B abduction/adduction (X, angle 3), "
      "C internal/external rotation (Y, angle 2), D flexion with the carrier strapped "
      "%.0f deg off\n\n",
      r.config.strap_offset_deg);
  std::printf(
      "  group calibration  driven |error|, 1 frame    driven |error|, %.1f s window   "
      "cross-talk max     paper max\n"
      "                     mean    var     max        mean    var     max          "
      "1 frame  window    (real device)\n",
      r.config.window_s);
  for (const auto& g : r.groups) {
    const int k = g.name[0] - 'A';
    char paper[16] = "-";
    if (k >= 0 && k < 3) std::snprintf(paper, sizeof paper, "%.2f°", kPaperMaxDeg[k]);
    const auto& f = g.single_frame;
    std::printf("  %-5s %-11s  %.3f° %.5f %.3f°     %.3f° %.5f %.3f°       %6.3f° %6.3f°   %s\n",
                g.name.c_str(), calibrationName(g.calibration), f.driven.mean_deg,
                f.driven.variance_deg2, f.driven.max_deg, g.window.driven.mean_deg,
                g.window.driven.variance_deg2, g.window.driven.max_deg, f.crosstalk.max_deg,
                g.window.crosstalk.max_deg, paper);
  }
  std::printf(
      "\n  per-frame driven-angle SD, predicted (white-noise propagation) vs observed; "
      "calibrated axis error\n");
  for (const auto& g : r.groups)
    std::printf("  %-5s %-11s  predicted %.4f°  observed %.4f°   axis error max %.3f°\n",
                g.name.c_str(), calibrationName(g.calibration), g.predicted_frame_sd_deg,
                g.observed_frame_sd_deg, g.max_calibration_axis_error_deg);
}

bool within(double v, double lo, double hi) {
  return v >= lo && v <= hi;  // false for NaN
}

// Usage errors in words; empty when the options are valid.
std::string checkOptions(const AccuracyOptions& o) {
  if (o.noise_mm && o.noise_model != "white")
    return "--noise-mm is the white model's; give --noise-model white, or use --distortion-mm "
           "and --jitter-mm";
  if (o.noise_mm && !within(*o.noise_mm, 0, 10)) return "--noise-mm must be between 0 and 10";
  if (!within(o.distortion_mm, 0, 10)) return "--distortion-mm must be between 0 and 10";
  if (!within(o.correlation_mm, 10, 10000)) return "--correlation-mm must be between 10 and 10000";
  if (!within(o.jitter_mm, 0, 10)) return "--jitter-mm must be between 0 and 10";
  if (!within(o.jitter_tau_s, 0, 100)) return "--jitter-tau-s must be between 0 and 100";
  if (!within(o.max_misalignment_deg, 0, 45))
    return "--max-misalignment-deg must be between 0 and 45";
  if (!within(o.window_s, 0.001, 60)) return "--window-s must be between 0.001 and 60";
  if (o.trials < 1) return "--trials must be at least 1";
  return {};
}

AccuracyConfig configFrom(const AccuracyOptions& o) {
  AccuracyConfig c =
      o.setup == "paper" ? AccuracyConfig::paperSetup() : AccuracyConfig::recommendedSetup();
  NoiseConfig& n = c.noise;
  n.model = o.noise_model == "white" ? NoiseModel::White : NoiseModel::Polaris;
  n.white_rms3d_mm = o.noise_mm.value_or(0.25);
  n.distortion_rms3d_mm = o.distortion_mm;
  n.correlation_mm = o.correlation_mm;
  n.jitter_rms3d_mm = o.jitter_mm;
  n.jitter_tau_s = o.jitter_tau_s;
  c.max_misalignment_deg = o.max_misalignment_deg;
  if (o.calibration)
    c.calibration = *o.calibration == "landmarks"    ? AccuracyCalibration::Landmarks
                    : *o.calibration == "functional" ? AccuracyCalibration::Functional
                                                     : AccuracyCalibration::None;
  c.window_s = o.window_s;
  c.trials_per_group = o.trials;
  c.seed = o.seed;
  return c;
}

}  // namespace

int runAccuracy(const AccuracyOptions& o) {
  if (const std::string bad = checkOptions(o); !bad.empty()) throw UsageError(bad);
  // a functional trial that SARA refuses ends through the one guard (app/command_guard.h)
  const AccuracyReport report = runAccuracyStudy(configFrom(o));
  if (o.json)
    printJson(report);
  else
    printTable(report);
  return kExitOk;
}

}  // namespace romscope::app
