// Tests the labeled side of core/sim/exam_model.cpp's SimFrame: per-carrier markers, visibility
// and poses agree with the shuffled strays and with the carrier definitions.
#include <cmath>

#include <Eigen/LU>
#include <doctest/doctest.h>

#include "core/sim/exam_model.h"

using namespace romscope;

TEST_CASE("SimFrame's labeled carrier markers are the strays, unshuffled, on the true poses") {
  ExamConfig cfg;
  cfg.phantom_probability = 0;
  cfg.seed = 5;
  ExamSimulator sim(cfg);
  const CarrierDefinition* defs[2] = {&cfg.proximal, &cfg.distal};
  SimFrame f;
  long occluded_frames = 0;
  while (sim.next(&f)) {
    int visible = 0;
    for (int c = 0; c < 2; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      REQUIRE(f.carrier_count[cc] == static_cast<int>(defs[c]->markers_mm.size()));
      for (int i = 0; i < f.carrier_count[cc]; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Vector3d ideal =
            f.carrier_rotation[cc] * defs[c]->markers_mm[k] + f.carrier_translation[cc];
        // noise is 0.25 mm 3D RMS: far below 3 mm; an occluded marker sits exactly on its pose
        CHECK((f.carrier_markers[cc][k] - ideal).norm() < 3.0);
        if (!f.carrier_visible[cc][k]) {
          CHECK((f.carrier_markers[cc][k] - ideal).norm() < 1e-9);
          continue;
        }
        ++visible;
        bool in_strays = false;
        for (int s = 0; s < f.stray_count; ++s)
          in_strays =
              in_strays || f.strays[static_cast<std::size_t>(s)] == f.carrier_markers[cc][k];
        CHECK(in_strays);
      }
      CHECK((f.carrier_rotation[cc].transpose() * f.carrier_rotation[cc] -
             Eigen::Matrix3d::Identity())
                .norm() < 1e-12);
      CHECK(f.carrier_rotation[cc].determinant() == doctest::Approx(1.0));
    }
    CHECK(visible == f.stray_count);
    if (visible < 8) ++occluded_frames;
  }
  CHECK(occluded_frames > 20);  // the 0.6 s occlusion of a distal marker
}
