// The synthetic subject's marker noise is the one model (core/tracking/marker_noise.h): the
// config's MarkerNoiseSpec is a 3D RMS, drawn as isotropic Gaussian noise of SD rms/√3 per axis.
// The same subject without noise gives the true positions, so the difference is the noise itself.
#include <array>
#include <cmath>
#include <cstddef>

#include <doctest/doctest.h>

#include "core/sim/anatomical_subject.h"

using namespace romscope;

namespace {

// The noise samples of a static trial: the noisy trial minus the same subject's noise-free one.
struct NoiseSample {
  std::array<double, 3> sum{}, sum_sq{};  // per axis
  std::size_t per_axis = 0;               // samples on each axis
};

NoiseSample noiseOf(const MarkerNoiseSpec& noise, double seconds) {
  AnatomicalSubjectConfig config;
  config.joint = Joint::Knee;
  config.seed = 9;
  const TrcData truth = AnatomicalSubject(config).staticTrial(seconds);
  config.noise = noise;
  const TrcData noisy = AnatomicalSubject(config).staticTrial(seconds);
  REQUIRE(noisy.coords_mm.size() == truth.coords_mm.size());
  NoiseSample s;
  for (std::size_t i = 0; i < truth.coords_mm.size(); ++i) {
    const double e = noisy.coords_mm[i] - truth.coords_mm[i];
    s.sum[i % 3] += e;
    s.sum_sq[i % 3] += e * e;
  }
  s.per_axis = truth.coords_mm.size() / 3;
  return s;
}

}  // namespace

TEST_CASE("the subject's marker noise has the spec's 3D RMS, rms/sqrt(3) on each axis") {
  const MarkerNoiseSpec spec{0.5};
  const NoiseSample s = noiseOf(spec, 10.0);
  const auto n = static_cast<double>(s.per_axis);
  REQUIRE(n > 5000);
  const double sigma = spec.rms3d_mm / std::sqrt(3.0);
  // The sample SD of n normal draws has a relative standard error of 1/sqrt(2n) and their mean
  // an SE of sigma/sqrt(n); 5 standard errors: a false failure about once in 3 million runs,
  // while a spec read as a per-axis SD (sqrt(3) = 73 % too wide) is far outside.
  const double sd_bound = 5.0 / std::sqrt(2.0 * n);
  double sum_sq_3d = 0;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    CAPTURE(axis);
    const double mean = s.sum[axis] / n;
    const double sd = std::sqrt(s.sum_sq[axis] / n - mean * mean);
    CHECK(std::abs(mean) <= 5.0 * sigma / std::sqrt(n));
    CHECK(std::abs(sd / sigma - 1.0) <= sd_bound);
    sum_sq_3d += s.sum_sq[axis];
  }
  // the 3D RMS pools the three axes: 3n squares, relative SE 1/sqrt(2 * 3n)
  const double rms3d = std::sqrt(sum_sq_3d / n);
  CHECK(std::abs(rms3d / spec.rms3d_mm - 1.0) <= 5.0 / std::sqrt(6.0 * n));
}

TEST_CASE("a zero spec leaves the markers where the subject puts them") {
  const NoiseSample s = noiseOf(MarkerNoiseSpec{0.0}, 1.0);
  REQUIRE(s.per_axis > 0);
  for (std::size_t axis = 0; axis < 3; ++axis) CHECK(s.sum_sq[axis] == 0.0);
}
