#pragma once
// Marker-error models for the accuracy study (accuracy_study.h).
//  - white: independent Gaussian noise per marker and frame (averaging removes it as 1/√N);
//  - polaris: a spatially smooth volumetric distortion, fixed for a trial (averaging cannot remove
//    it: every frame of a still window sees the same displacement), plus frame-to-frame jitter
//    that is AR(1)-correlated in time (averaging a window removes it more slowly than 1/√N).
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/tracking/carrier.h"

namespace romscope {

enum class NoiseModel { White, Polaris };

struct NoiseConfig {
  NoiseModel model = NoiseModel::Polaris;
  double white_rms3d_mm = 0.25;  // white: per marker and frame, 3D RMS
  // polaris: the Spectra/Vicra acceptance figure (≤ 0.25 mm 3D RMS volumetric accuracy) taken
  // as wholly systematic, which is the conservative reading of a maximum
  double distortion_rms3d_mm = 0.25;
  double correlation_mm = 300;  // Gaussian correlation length of the field
  // low end of the 0.08–0.10 mm jitter measured on NDI IR trackers (Spectra, Vega, Vicra) in a
  // longitudinal QA study (Comput Assist Surg 2023, doi 10.1080/24699322.2023.2275522)
  double jitter_rms3d_mm = 0.08;
  double jitter_tau_s = 0.1;  // AR(1) time constant (assumed: NDI publishes no spectrum); 0 = white

  // the frame-to-frame part (white: all of it; polaris: the jitter), what the pipeline's
  // predicted SD describes
  double frameRms3dMm() const;
  std::string describe() const;  // the model, its figures and the assumption behind each
};

// The Spectra pyramid the field is scaled over (as the emulator's inMeasurementVolume):
// 950 ≤ −z ≤ 2400 mm, |x| ≤ 0.32·|z|, |y| ≤ 0.28·|z|; sampled on an 8×8×8 grid.
std::vector<Eigen::Vector3d> polarisVolumeSamples();

// d(x) = Σ a_k·cos(ω_k·x + φ_k): random Fourier features with ω_k ~ N(0, I/ℓ²), so that each
// component has the squared-exponential covariance exp(−|x−y|²/2ℓ²); rescaled so that the RMS of
// |d| over polarisVolumeSamples() is exactly the requested figure.
class DistortionField {
 public:
  static constexpr int kModes = 32;
  DistortionField() = default;  // zero everywhere
  DistortionField(double rms3d_mm, double correlation_mm, std::mt19937& rng);
  Eigen::Vector3d operator()(const Eigen::Vector3d& x_mm) const;
  double rmsOverVolume() const;

 private:
  struct Mode {
    Eigen::Vector3d amplitude_mm, omega_per_mm;
    double phase = 0;
  };
  std::vector<Mode> modes_;
};

// One trial's marker error: the field is drawn once (at construction); the jitter is a stationary
// AR(1) process per marker coordinate, restarted (fresh stationary draw) by startWindow().
class MarkerNoise {
 public:
  MarkerNoise(const NoiseConfig& config, double rate_hz, std::mt19937& rng);
  // The same camera (field) seen with another jitter stream, e.g. a calibration trial's.
  MarkerNoise(const NoiseConfig& config, double rate_hz, const DistortionField& field,
              std::mt19937& rng);
  void startWindow();
  // One frame: measured = true + field(true) + jitter; advances the jitter by one frame.
  void observe(std::span<const Eigen::Vector3d> true_mm, CarrierObservation* obs);
  const DistortionField& field() const { return field_; }

 private:
  NoiseConfig config_;
  std::mt19937* rng_;
  DistortionField field_;
  double sigma_ = 0;  // per-axis SD of the frame-to-frame part
  double rho_ = 0;    // AR(1) coefficient per frame
  std::normal_distribution<double> unit_{0.0, 1.0};
  std::vector<Eigen::Vector3d> state_;
};

}  // namespace romscope
