// calibrate() as `romscope calibrate` runs it, without file reading: a 10 s static trial and two
// 30 s functional trials at 60 Hz (0.25 mm noise, carriers 20–60° off the anatomy). The synthetic
// subject has one joint, so the two functional trials are two SCoRE hip trials of one subject.
#include <benchmark/benchmark.h>

#include "core/calibration/calibration.h"
#include "core/sim/anatomical_subject.h"

namespace {

void BM_Calibrate_static10s_functional2x30s(benchmark::State& state) {
  romscope::AnatomicalSubjectConfig sc;
  sc.joint = romscope::Joint::Hip;
  sc.noise = romscope::MarkerNoiseSpec{0.25};  // the Polaris figure, 3D RMS
  sc.landmark_joint_centres = false;
  const romscope::AnatomicalSubject subject(sc);
  romscope::CalibrationInput in;
  in.marker_set = subject.markerSet();
  in.static_trial = subject.staticTrial(10.0);
  in.static_source = "static";
  for (int k = 0; k < 2; ++k)
    in.functional.push_back({romscope::Joint::Hip, romscope::Side::Right,
                             subject.functionalTrial(30.0, 50.0).data, "functional"});
  for (auto _ : state) {
    auto cal = romscope::calibrate(in);
    benchmark::DoNotOptimize(cal);
  }
}

}  // namespace

BENCHMARK(BM_Calibrate_static10s_functional2x30s)->Unit(benchmark::kMillisecond);
