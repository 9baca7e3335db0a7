// Tests core/measure/accuracy_study.cpp: the accuracy targets at the default settings.
#include "core/measure/accuracy_study.h"

#include <doctest/doctest.h>

using namespace romscope;

TEST_CASE("accuracy study: every group's max error <= 0.10 deg, SD within 10 % of predicted") {
  const AccuracyReport r = runAccuracyStudy();
  CHECK(r.noise_model.find("0.250 mm 3D RMS") != std::string::npos);
  for (const auto& g : r.groups) {
    INFO("group " << g.name);
    CHECK(g.trials.size() == 10);
    CHECK(g.closed_form.max_deg <= 0.10);
    CHECK(g.gauss_newton.max_deg <= 0.10);
    CHECK(g.closed_form.mean_deg <= g.closed_form.max_deg);
    CHECK(g.max_solver_difference_deg < 1e-9);
    CHECK(g.observed_frame_sd_deg == doctest::Approx(g.predicted_frame_sd_deg).epsilon(0.10));
  }
  CHECK(r.groups[0].trials.back().target_deg == 150);
  CHECK(r.groups[1].trials.back().target_deg == 180);
}

TEST_CASE("accuracy study responds to the noise level (errors scale with sigma)") {
  AccuracyConfig quiet, loud;
  quiet.noise_rms3d_mm = 0.05;
  loud.noise_rms3d_mm = 1.0;
  const AccuracyReport a = runAccuracyStudy(quiet), b = runAccuracyStudy(loud);
  for (int k = 0; k < 3; ++k) {
    CHECK(b.groups[k].predicted_frame_sd_deg ==
          doctest::Approx(20 * a.groups[k].predicted_frame_sd_deg).epsilon(0.01));
    CHECK(b.groups[k].closed_form.mean_deg > a.groups[k].closed_form.mean_deg);
  }
  AccuracyConfig none;
  none.noise_rms3d_mm = 0;
  for (const auto& g : runAccuracyStudy(none).groups) CHECK(g.closed_form.max_deg < 1e-9);
}
