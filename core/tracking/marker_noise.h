#pragma once
// The one marker-noise figure romscope states its models in (docs/accuracy-model.md): a 3D RMS in
// mm, the root mean square of the 3D distance between a marker's reported and true positions.
// That is the figure NDI quotes for the Polaris (≤ 0.25 mm for a passive marker stepped through
// the pyramid volume). A simulator drawing Gaussian noise per coordinate uses perAxisSdMm():
// three independent axes of SD σ give E|e|² = 3σ², so σ = rms3d/√3. This is the one place that
// conversion is written; the emulator, the synthetic subjects, the accuracy study and the
// predicted SD (MarkerNoiseSpec{rms}.perAxisSdMm() → PipelineConfig::marker_sigma_mm) read it.
#include <cmath>

namespace romscope {

struct MarkerNoiseSpec {
  static constexpr double kPolarisPassiveRms3dMm = 0.25;  // NDI's acceptance figure

  double rms3d_mm = kPolarisPassiveRms3dMm;

  // the per-coordinate SD of isotropic Gaussian noise with this 3D RMS
  double perAxisSdMm() const { return rms3d_mm / std::sqrt(3.0); }
  static MarkerNoiseSpec fromPerAxisSd(double sd_mm) { return {sd_mm * std::sqrt(3.0)}; }
};

}  // namespace romscope
