#include "core/measure/accuracy_study.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "core/geometry/rotation.h"
#include "core/geometry/uncertainty.h"
#include "core/measure/pipeline.h"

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
constexpr GroupSpec kGroups[3] = {
    {"A", "flexion/extension (Z, angle 1)", 2, 0, 15, 150},
    {"B", "abduction/adduction (X, angle 3)", 0, 2, 18, 180},
    {"C", "internal/external rotation (Y, angle 2)", 1, 1, -80, 80},
};

double wrap180(double deg) {
  return deg - 360.0 * std::round(deg / 360.0);
}

double targetAngle(const GroupSpec& g, int trial, int trials) {
  if (trials == 1) return g.to_deg;
  return g.from_deg + (g.to_deg - g.from_deg) * trial / (trials - 1);
}

void summarise(const std::vector<double>& abs_errors, SolverErrors* out) {
  const double n = static_cast<double>(abs_errors.size());
  double sum = 0, max = 0;
  for (double e : abs_errors) sum += e, max = std::max(max, e);
  out->mean_deg = sum / n;
  double ss = 0;
  for (double e : abs_errors) ss += (e - out->mean_deg) * (e - out->mean_deg);
  out->variance_deg2 = n > 1 ? ss / (n - 1) : 0.0;
  out->max_deg = max;
}

// Marker positions of the phantom with its carrier frame at world rotation C and origin o.
void place(const CarrierDefinition& def, const Eigen::Matrix3d& F, const Eigen::Matrix3d& C,
           const Eigen::Vector3d& origin, std::normal_distribution<double>& noise,
           std::mt19937& rng, CarrierObservation* obs) {
  // world = C·Fᵀ·(m − m1) + origin: the definition frame F maps onto C
  const Eigen::Matrix3d W = C * F.transpose();
  obs->count = static_cast<int>(def.markers_mm.size());
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
    obs->position_mm[i] = W * (def.markers_mm[i] - def.markers_mm[0]) + origin +
                          Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    obs->visible[i] = true;
  }
}

}  // namespace

CarrierDefinition AccuracyConfig::defaultPhantom() {
  // NDI passive tool 8700339 marker layout (mm), as on the seed paper's phantom
  return {"phantom", {{0, 0, 0}, {0, 28.59, 41.02}, {0, 0, 88.0}, {0, -44.32, 40.45}}};
}

AccuracyReport runAccuracyStudy(const AccuracyConfig& cfg) {
  AccuracyReport report;
  report.config = cfg;
  const double sigma = cfg.noise_rms3d_mm / std::sqrt(3.0);
  char model[256];
  std::snprintf(model, sizeof model,
                "isotropic Gaussian white noise on every marker coordinate, %.3f mm 3D RMS per "
                "marker per frame (sigma %.4f mm per axis), independent between markers and frames",
                cfg.noise_rms3d_mm, sigma);
  report.noise_model = model;

  std::mt19937 rng(cfg.seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const int window = std::max(1, static_cast<int>(std::lround(cfg.rate_hz * cfg.window_s)));
  const Eigen::Matrix3d F = *carrierFrame(cfg.phantom.markers_mm);
  // the protractor stands in the Polaris Spectra volume, tilted toward the camera
  const Eigen::Matrix3d mount =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix();
  const Eigen::Vector3d origin(30, -60, -1400);

  PipelineConfig pc;
  pc.sequence = *parseEulerSequence("ZYX");
  pc.distal = cfg.phantom;
  pc.marker_sigma_mm = sigma;
  PipelineConfig pg = pc;
  pg.solver = FitSolver::GaussNewton;

  for (int g = 0; g < 3; ++g) {
    const GroupSpec& spec = kGroups[g];
    AccuracyGroup& out = report.groups[static_cast<std::size_t>(g)];
    out.name = spec.name;
    out.motion = spec.motion;
    out.angle_index = spec.angle_index;
    std::vector<double> err_cf, err_gn;
    double pred_var_sum = 0, obs_var_sum = 0, reading_var_sum = 0;
    long frames = 0;
    for (int t = 0; t < cfg.trials_per_group; ++t) {
      const double target = targetAngle(spec, t, cfg.trials_per_group);
      MeasurementPipeline closed(pc), gauss(pg);
      CarrierObservation obs;
      closed.beginNeutral();
      gauss.beginNeutral();
      for (int k = 0; k < window; ++k) {
        place(cfg.phantom, F, mount, origin, noise, rng, &obs);
        closed.addNeutral(obs);
        gauss.addNeutral(obs);
      }
      closed.finishNeutral();
      gauss.finishNeutral();
      const Eigen::Matrix3d turned = mount * axisRotation(spec.axis, target * kRadPerDeg);
      double sum_cf = 0, sum_gn = 0, pred_var = 0;
      for (int k = 0; k < window; ++k) {
        place(cfg.phantom, F, turned, origin, noise, rng, &obs);
        const AngleFrame a = closed.process(obs, nullptr);
        const AngleFrame b = gauss.process(obs, nullptr);
        // angles are circular: average the wrapped difference from the target (±180° safe)
        const double va = target + wrap180(a.raw_deg[spec.angle_index] - target);
        const double vb = target + wrap180(b.raw_deg[spec.angle_index] - target);
        sum_cf += va;
        sum_gn += vb;
        const double sd = a.raw_sd_deg[spec.angle_index];
        pred_var += sd * sd;
        obs_var_sum += (va - target) * (va - target);
        out.max_solver_difference_deg = std::max(out.max_solver_difference_deg, std::abs(va - vb));
        ++frames;
      }
      pred_var_sum += pred_var;
      // a reading averages the window: its variance is the current-frame part / N plus the
      // neutral part (already averaged); the pipeline's SD holds both, so split them here
      const double neutral_var = [&] {
        const Eigen::Matrix3d cov = closed.neutralDistal().covariance;
        const auto R = axisRotation(spec.axis, target * kRadPerDeg);
        const auto e = decomposeEuler(R, closed.sequence());
        const double sd =
            eulerAngleSd(closed.sequence(), e.rad, R.transpose() * cov * R)[spec.angle_index];
        return sd * sd;
      }();
      reading_var_sum += (pred_var / window - neutral_var) / window + neutral_var;
      const AccuracyTrial trial{target, sum_cf / window, sum_gn / window};
      out.trials.push_back(trial);
      err_cf.push_back(std::abs(trial.closed_form_deg - target));
      err_gn.push_back(std::abs(trial.gauss_newton_deg - target));
    }
    summarise(err_cf, &out.closed_form);
    summarise(err_gn, &out.gauss_newton);
    out.predicted_frame_sd_deg = std::sqrt(pred_var_sum / static_cast<double>(frames));
    out.observed_frame_sd_deg = std::sqrt(obs_var_sum / static_cast<double>(frames));
    out.predicted_reading_sd_deg = std::sqrt(reading_var_sum / cfg.trials_per_group);
  }
  return report;
}

}  // namespace romscope
