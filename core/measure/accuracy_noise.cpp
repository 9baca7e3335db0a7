#include "core/measure/accuracy_noise.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/tracking/marker_noise.h"

namespace romscope {

double NoiseConfig::frameRms3dMm() const {
  return model == NoiseModel::White ? white_rms3d_mm : jitter_rms3d_mm;
}

std::string NoiseConfig::describe() const {
  char text[900];
  if (model == NoiseModel::White) {
    std::snprintf(text, sizeof text,
                  "white: isotropic Gaussian noise on every marker coordinate, %.3f mm 3D RMS per "
                  "marker per frame (sigma %.4f mm per axis), independent between markers and "
                  "frames (an idealised tracker: averaging N frames removes it as 1/sqrt(N))",
                  white_rms3d_mm, MarkerNoiseSpec{white_rms3d_mm}.perAxisSdMm());
  } else {
    std::snprintf(
        text, sizeof text,
        "polaris: (1) a smooth volumetric distortion field, %.3f mm 3D RMS over the Spectra "
        "pyramid volume (the Spectra/Vicra acceptance figure, <= 0.25 mm 3D RMS, taken as wholly "
        "systematic: conservative), correlation length %.0f mm (%d random Fourier modes, "
        "squared-exponential covariance; assumed: NDI publishes no error map), drawn anew for "
        "every trial and fixed within it, so averaging does not remove it; (2) frame-to-frame "
        "jitter %.3f mm 3D RMS per marker (the low end of 0.08-0.10 mm measured on NDI IR "
        "trackers in a QA study, doi 10.1080/24699322.2023.2275522), %s",
        distortion_rms3d_mm, correlation_mm, DistortionField::kModes, jitter_rms3d_mm,
        jitter_tau_s > 0 ? "AR(1)-correlated in time" : "white in time");
    if (jitter_tau_s > 0) {
      const std::size_t n = std::strlen(text);
      std::snprintf(text + n, sizeof text - n,
                    " with time constant %.2f s (assumed: air and thermal drift; NDI publishes no "
                    "spectrum)",
                    jitter_tau_s);
    }
  }
  return text;
}

std::vector<Eigen::Vector3d> polarisVolumeSamples() {
  std::vector<Eigen::Vector3d> out;
  constexpr int n = 8;
  out.reserve(n * n * n);
  for (int k = 0; k < n; ++k) {
    const double z = -(950.0 + (2400.0 - 950.0) * (k + 0.5) / n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = 0.32 * -z * (2.0 * (i + 0.5) / n - 1.0);
        const double y = 0.28 * -z * (2.0 * (j + 0.5) / n - 1.0);
        out.emplace_back(x, y, z);
      }
  }
  return out;
}

DistortionField::DistortionField(double rms3d_mm, double correlation_mm, std::mt19937& rng) {
  if (!(rms3d_mm > 0)) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * 3.14159265358979323846);
  modes_.resize(kModes);
  for (Mode& m : modes_) {
    m.amplitude_mm = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    m.omega_per_mm = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) / correlation_mm;
    m.phase = phase(rng);
  }
  // scale to the stated RMS over the volume (the spec is an RMS over positions, not an expectation)
  const double scale = rms3d_mm / rmsOverVolume();
  for (Mode& m : modes_) m.amplitude_mm *= scale;
}

Eigen::Vector3d DistortionField::operator()(const Eigen::Vector3d& x_mm) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const Mode& m : modes_) d += m.amplitude_mm * std::cos(m.omega_per_mm.dot(x_mm) + m.phase);
  return d;
}

double DistortionField::rmsOverVolume() const {
  if (modes_.empty()) return 0;
  const auto samples = polarisVolumeSamples();
  double ss = 0;
  for (const auto& x : samples) ss += (*this)(x).squaredNorm();
  return std::sqrt(ss / static_cast<double>(samples.size()));
}

MarkerNoise::MarkerNoise(const NoiseConfig& config, double rate_hz, std::mt19937& rng)
    : MarkerNoise(config, rate_hz,
                  config.model == NoiseModel::Polaris
                      ? DistortionField(config.distortion_rms3d_mm, config.correlation_mm, rng)
                      : DistortionField(),
                  rng) {}

MarkerNoise::MarkerNoise(const NoiseConfig& config, double rate_hz, const DistortionField& field,
                         std::mt19937& rng)
    : config_(config), rng_(&rng) {
  if (config.model == NoiseModel::White) {
    sigma_ = MarkerNoiseSpec{config.white_rms3d_mm}.perAxisSdMm();
    return;
  }
  field_ = field;
  sigma_ = MarkerNoiseSpec{config.jitter_rms3d_mm}.perAxisSdMm();
  rho_ = config.jitter_tau_s > 0 ? std::exp(-1.0 / (rate_hz * config.jitter_tau_s)) : 0.0;
}

void MarkerNoise::startWindow() {
  state_.clear();  // refilled from the stationary distribution on the next frame
}

void MarkerNoise::observe(std::span<const Eigen::Vector3d> true_mm, CarrierObservation* obs) {
  const bool fresh = state_.size() != true_mm.size();
  if (fresh) state_.assign(true_mm.size(), Eigen::Vector3d::Zero());
  // stationary AR(1): e' = ρ·e + √(1−ρ²)·σ·w; a fresh window starts from e ~ N(0, σ²)
  const double innovation = fresh ? sigma_ : sigma_ * std::sqrt(1.0 - rho_ * rho_);
  const double keep = fresh ? 0.0 : rho_;
  obs->count = static_cast<int>(true_mm.size());
  for (std::size_t i = 0; i < true_mm.size(); ++i) {
    Eigen::Vector3d& e = state_[i];
    const Eigen::Vector3d w(unit_(*rng_), unit_(*rng_), unit_(*rng_));
    e = keep * e + innovation * w;
    obs->position_mm[i] = true_mm[i] + field_(true_mm[i]) + e;
    obs->visible[i] = true;
  }
}

}  // namespace romscope
