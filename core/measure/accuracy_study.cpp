#include "core/measure/accuracy_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/measure/accuracy_trial.h"

namespace romscope {
namespace {

struct GroupSpec {
  const char* name;
  const char* motion;
  int axis;         // carrier-frame axis the protractor turns about
  int angle_index;  // index of that axis in Z-Y-X
  double from_deg, to_deg;
};

// Clinical ranges: elbow/knee flexion to 150°, shoulder abduction to 180°, rotation ±80°.
constexpr GroupSpec kGroups[4] = {
    {"A", "flexion/extension (Z, angle 1)", 2, 0, 15, 150},
    {"B", "abduction/adduction (X, angle 3)", 0, 2, 18, 180},
    {"C", "internal/external rotation (Y, angle 2)", 1, 1, -80, 80},
    {"D", "flexion, carrier strapped off the axis (Z, angle 1)", 2, 0, 15, 150},
};

double targetAngle(const GroupSpec& g, int trial, int trials) {
  if (trials == 1) return g.to_deg;
  return g.from_deg + (g.to_deg - g.from_deg) * trial / (trials - 1);
}

ErrorStats summarise(const std::vector<double>& abs_errors) {
  ErrorStats out;
  const double n = static_cast<double>(abs_errors.size());
  double sum = 0;
  for (double e : abs_errors) sum += e, out.max_deg = std::max(out.max_deg, e);
  out.mean_deg = sum / n;
  double ss = 0;
  for (double e : abs_errors) ss += (e - out.mean_deg) * (e - out.mean_deg);
  out.variance_deg2 = n > 1 ? ss / (n - 1) : 0.0;
  return out;
}

ReadingErrors readingErrors(const std::vector<AccuracyTrial>& trials, int driven, bool window) {
  std::vector<double> d, x;
  for (const auto& t : trials) {
    const Eigen::Vector3d& e = window ? t.window_error_deg : t.frame_error_deg;
    d.push_back(std::abs(e[driven]));
    x.push_back(std::max(std::abs(e[(driven + 1) % 3]), std::abs(e[(driven + 2) % 3])));
  }
  return {summarise(d), summarise(x)};
}

std::string describeProtocol(const AccuracyConfig& c) {
  char text[700];
  std::snprintf(
      text, sizeof text,
      "set-up %s: carrier \"%s\" (%zu markers), %s fit, single carrier, sequence ZYX (paper "
      "mode); neutral = mean of a %.2f s still window at %.0f Hz; each reading scored as its "
      "first frame and as the window mean; protractor axis off the carrier axis by a random "
      "0-%.1f deg per trial, hinge 100 mm from the carrier; groups A-C read with calibration "
      "\"%s\"; group D strapped %.0f deg off, pointer landmarks %.1f mm RMS per point",
      c.setup.c_str(), c.phantom.name.c_str(), c.phantom.markers_mm.size(),
      c.solver == FitSolver::GaussNewton ? "Gauss-Newton" : "closed-form", c.window_s, c.rate_hz,
      c.max_misalignment_deg, calibrationName(c.calibration), c.strap_offset_deg,
      c.pointer_rms3d_mm);
  return text;
}

// One group (or, for D, one group per calibration) over every trial.
void runGroup(const AccuracyConfig& cfg, int g, std::span<const AccuracyCalibration> cals,
              AccuracyReport* report) {
  const GroupSpec& spec = kGroups[g];
  std::vector<AccuracyGroup> out(cals.size());
  std::vector<double> pred(cals.size()), obs(cals.size());
  long frames = 0;
  for (int t = 0; t < cfg.trials_per_group; ++t) {
    accuracy::TrialSpec ts{spec.axis, spec.angle_index, targetAngle(spec, t, cfg.trials_per_group),
                           g == 3 ? cfg.strap_offset_deg : cfg.max_misalignment_deg, g != 3};
    // one stream per (seed, group, trial): a trial's scene does not depend on the others
    std::seed_seq seq{cfg.seed, static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t)};
    std::seed_seq cal_seq{cfg.seed, static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t),
                          0xCA1u};
    std::mt19937 rng(seq), cal_rng(cal_seq);
    const auto o = accuracy::runTrial(cfg, ts, cals, rng, cal_rng);
    for (std::size_t k = 0; k < cals.size(); ++k) {
      out[k].trials.push_back(o.trials[k]);
      pred[k] += o.predicted_var[k];
      obs[k] += o.observed_var[k];
    }
    frames += o.frames;
  }
  for (std::size_t k = 0; k < cals.size(); ++k) {
    AccuracyGroup& grp = out[k];
    grp.name = spec.name;
    grp.motion = spec.motion;
    grp.angle_index = spec.angle_index;
    grp.calibration = cals[k];
    grp.single_frame = readingErrors(grp.trials, spec.angle_index, false);
    grp.window = readingErrors(grp.trials, spec.angle_index, true);
    grp.predicted_frame_sd_deg = std::sqrt(pred[k] / static_cast<double>(frames));
    grp.observed_frame_sd_deg = std::sqrt(obs[k] / static_cast<double>(frames));
    for (const auto& t : grp.trials)
      grp.max_calibration_axis_error_deg =
          std::max(grp.max_calibration_axis_error_deg, t.calibration_axis_error_deg);
    report->groups.push_back(std::move(grp));
  }
}

}  // namespace

const char* calibrationName(AccuracyCalibration c) {
  switch (c) {
    case AccuracyCalibration::Landmarks:
      return "landmarks";
    case AccuracyCalibration::Functional:
      return "functional";
    default:
      return "none";
  }
}

CarrierDefinition AccuracyConfig::ndiFourMarker() {
  // NDI passive tool 8700339 marker layout (mm), from its .rom file (docs/combined-api.md)
  return {"ndi-8700339", {{0, 0, 0}, {0, 28.59, 41.02}, {0, 0, 88.0}, {0, -44.32, 40.45}}};
}

CarrierDefinition AccuracyConfig::paperTriangle() {
  // The paper's carriers hold three passive spheres; their geometry is not documented. Assumed:
  // a scalene triangle with sides 80, 59 and 74 mm (distinct by > 5 mm, as NDI tools need).
  return {"paper-triangle", {{0, 0, 0}, {80, 0, 0}, {28, 52, 0}}};
}

AccuracyConfig AccuracyConfig::paperSetup() {
  AccuracyConfig c;
  c.setup = "paper";
  c.phantom = paperTriangle();
  c.solver = FitSolver::GaussNewton;
  c.calibration = AccuracyCalibration::None;
  return c;
}

AccuracyConfig AccuracyConfig::recommendedSetup() {
  return AccuracyConfig{};
}

AccuracyReport runAccuracyStudy(const AccuracyConfig& cfg) {
  AccuracyReport report;
  report.config = cfg;
  report.noise_model = cfg.noise.describe();
  report.protocol = describeProtocol(cfg);
  for (int g = 0; g < 3; ++g) runGroup(cfg, g, std::span(&cfg.calibration, 1), &report);
  if (cfg.group_d) {
    constexpr AccuracyCalibration all[3] = {
        AccuracyCalibration::None, AccuracyCalibration::Landmarks, AccuracyCalibration::Functional};
    runGroup(cfg, 3, all, &report);
  }
  return report;
}

}  // namespace romscope
