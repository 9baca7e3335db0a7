// examStaticTrial's palpation error is the one marker-noise model (core/tracking/marker_noise.h):
// skin_error_mm is a 3D RMS, drawn as isotropic Gaussian offsets of SD skin_error_mm/√3 per axis.
// Without tracker noise, each landmark marker minus the simulator's true landmark is its offset.
#include <cmath>
#include <cstddef>
#include <string>

#include <doctest/doctest.h>

#include "core/sim/exam_model.h"
#include "core/tracking/marker_noise.h"

using namespace romscope;

namespace {

struct OffsetSum {
  double sum_sq_3d = 0;  // Σ |offset|²
  double sum_sq_axis[3] = {0, 0, 0};
  std::size_t landmarks = 0;
};

// Adds the landmark offsets of one static trial (one frame, no tracker noise) to `out`.
void addOffsets(const ExamConfig& subject, double skin_error_mm, OffsetSum* out) {
  const ExamStaticTrial st = examStaticTrial(subject, 1.0 / subject.rate_hz, skin_error_mm);
  REQUIRE(st.trial.frameCount() == 1);
  ExamConfig c = subject;  // the subject examStaticTrial places (no pointer, no session)
  c.pointer.reset();
  c.calibration_session = false;
  const auto truth = ExamSimulator(c).place(0, Eigen::Matrix3d::Identity(), false).landmarks;
  REQUIRE_FALSE(truth.empty());
  for (const auto& [key, p] : truth) {
    const auto column = st.trial.findLabel("LM." + key);
    REQUIRE(column.has_value());
    for (int k = 0; k < 3; ++k) {
      const double e = st.trial.coords_mm[*column * 3 + static_cast<std::size_t>(k)] - p[k];
      out->sum_sq_axis[k] += e * e;
      out->sum_sq_3d += e * e;
    }
    ++out->landmarks;
  }
}

}  // namespace

TEST_CASE("examStaticTrial: the palpation error has skin_error_mm's 3D RMS, rms/sqrt(3) per axis") {
  const double skin_error_mm = 2.0;
  OffsetSum s;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {  // each seed draws its own offsets
    ExamConfig c;
    c.joint = Joint::Elbow;
    c.side = Side::Right;
    c.noise_rms3d_mm = 0;
    c.misalign_seed = seed;
    addOffsets(c, skin_error_mm, &s);
  }
  const auto n = static_cast<double>(s.landmarks);  // draws per axis
  REQUIRE(n > 1000);
  const double rms3d = std::sqrt(s.sum_sq_3d / n);
  const double sigma = MarkerNoiseSpec{skin_error_mm}.perAxisSdMm();
  MESSAGE(s.landmarks << " landmark offsets: 3D RMS " << rms3d << " mm");
  // The RMS of 3n normal draws has a relative standard error of 1/sqrt(6n), per axis 1/sqrt(2n);
  // 5 standard errors: a false failure about once in 3 million runs, while skin_error_mm read as
  // a per-axis SD (sqrt(3) = 73 % too wide) is far outside.
  CHECK(std::abs(rms3d / skin_error_mm - 1.0) <= 5.0 / std::sqrt(6.0 * n));
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(std::abs(std::sqrt(s.sum_sq_axis[k] / n) / sigma - 1.0) <= 5.0 / std::sqrt(2.0 * n));
  }
}
