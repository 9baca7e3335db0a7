// Pipeline benchmarks: two labeled 3-marker carriers to joint angles per frame
// (two rigid fits + relative rotation + decomposition), without and with the per-frame
// uncertainty propagation and clinical mapping that `romscope analyze` writes.
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/geometry/euler.h"
#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"
#include "core/measure/pipeline.h"

namespace {

using romscope::CarrierDefinition;
using romscope::CarrierObservation;

const CarrierDefinition kProximal{"proximal", {{0, 0, 0}, {90, 0, 0}, {25, 70, 0}}};
const CarrierDefinition kDistal{"distal", {{0, 0, 0}, {0, 80, 0}, {-60, 20, 15}}};

struct Frames {
  std::vector<CarrierObservation> proximal, distal;
};

const Frames& frames() {
  static const Frames f = [] {
    Frames out;
    std::mt19937 rng(9);
    std::normal_distribution<double> n(0, 0.144);
    for (int k = 0; k < 256; ++k) {
      const double s = 2 * romscope::kPi * k / 256;
      const Eigen::Matrix3d Rp =
          Eigen::AngleAxisd(0.3 * std::sin(s), Eigen::Vector3d::UnitY()).matrix();
      const Eigen::Matrix3d Rd =
          Rp * Eigen::AngleAxisd(1.2 * (1 - std::cos(s)), Eigen::Vector3d::UnitZ()).matrix();
      for (int c = 0; c < 2; ++c) {
        const auto& def = c == 0 ? kProximal : kDistal;
        const Eigen::Matrix3d& R = c == 0 ? Rp : Rd;
        CarrierObservation obs;
        obs.count = 3;
        for (int i = 0; i < 3; ++i) {
          obs.position_mm[i] = R * def.markers_mm[i] + Eigen::Vector3d(0, 0, -1500) +
                               Eigen::Vector3d(n(rng), n(rng), n(rng));
          obs.visible[i] = true;
        }
        (c == 0 ? out.proximal : out.distal).push_back(obs);
      }
    }
    return out;
  }();
  return f;
}

// The bare chain: two fits, the relative rotation against a neutral, one decomposition. The
// carriers' conditioning depends on their definitions only and is computed once, as the pipeline
// does.
void BM_JointAngles_two_carriers(benchmark::State& state) {
  const Frames& f = frames();
  const auto seq = *romscope::parseEulerSequence("ZXY");
  const Eigen::Matrix3d neutral = Eigen::Matrix3d::Identity();
  std::size_t k = 0;
  std::array<Eigen::Vector3d, 3> pts;
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i) pts[i] = f.proximal[k].position_mm[i];
    const auto p = romscope::fitRigidClosedForm(kProximal.markers_mm, pts, {}, false);
    for (int i = 0; i < 3; ++i) pts[i] = f.distal[k].position_mm[i];
    const auto d = romscope::fitRigidClosedForm(kDistal.markers_mm, pts, {}, false);
    const Eigen::Matrix3d R = neutral.transpose() * (p.R.transpose() * d.R);
    auto e = romscope::decomposeEuler(R, seq);
    benchmark::DoNotOptimize(e);
    k = (k + 1) & 255;
  }
}

// The same chain with a calibration: the carriers' anatomical frames rebuilt every frame,
// (Cp·Ap)ᵀ·(Cd·Ad), then the decomposition (the "two calibrated carriers → angles").
void BM_JointAngles_calibrated(benchmark::State& state) {
  const Frames& f = frames();
  const auto seq = *romscope::parseEulerSequence("ZXY");
  const Eigen::Matrix3d Ap = romscope::expSO3(Eigen::Vector3d(0.3, -0.5, 0.2));
  const Eigen::Matrix3d Ad = romscope::expSO3(Eigen::Vector3d(-0.4, 0.1, 0.6));
  std::size_t k = 0;
  std::array<Eigen::Vector3d, 3> pts;
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i) pts[i] = f.proximal[k].position_mm[i];
    const auto p = romscope::fitRigidClosedForm(kProximal.markers_mm, pts, {}, false);
    for (int i = 0; i < 3; ++i) pts[i] = f.distal[k].position_mm[i];
    const auto d = romscope::fitRigidClosedForm(kDistal.markers_mm, pts, {}, false);
    const Eigen::Matrix3d R = (p.R * Ap).transpose() * (d.R * Ad);
    auto e = romscope::decomposeEuler(R, seq);
    benchmark::DoNotOptimize(e);
    k = (k + 1) & 255;
  }
}

// The full calibrated pipeline: gate (residual and inter-marker distances), anatomical frames,
// predicted SD, clinical angles, ROM capture; no neutral.
void BM_Pipeline_calibrated(benchmark::State& state) {
  const Frames& f = frames();
  romscope::PipelineConfig cfg;
  cfg.preset = romscope::jointPreset(romscope::Joint::Knee, romscope::Side::Left);
  cfg.proximal = kProximal;
  cfg.distal = kDistal;
  cfg.anatomy =
      romscope::AnatomicalAlignment{romscope::expSO3(Eigen::Vector3d(-0.4, 0.1, 0.6)),
                                    romscope::expSO3(Eigen::Vector3d(0.3, -0.5, 0.2)), true};
  cfg.gate = romscope::FrameGate{};
  romscope::MeasurementPipeline pipeline(cfg);
  std::size_t k = 0;
  for (auto _ : state) {
    auto a = pipeline.process(f.distal[k], &f.proximal[k], static_cast<long>(k), 0.0);
    benchmark::DoNotOptimize(a);
    k = (k + 1) & 255;
  }
}

// The full per-frame pipeline (adds predicted SD, clinical angles, ROM capture).
void BM_Pipeline_two_carriers(benchmark::State& state) {
  const Frames& f = frames();
  romscope::PipelineConfig cfg;
  cfg.preset = romscope::jointPreset(romscope::Joint::Knee, romscope::Side::Left);
  cfg.proximal = kProximal;
  cfg.distal = kDistal;
  romscope::MeasurementPipeline pipeline(cfg);
  pipeline.beginNeutral();
  pipeline.addNeutral(f.distal[0], &f.proximal[0]);
  pipeline.finishNeutral();
  std::size_t k = 0;
  for (auto _ : state) {
    auto a = pipeline.process(f.distal[k], &f.proximal[k], static_cast<long>(k), 0.0);
    benchmark::DoNotOptimize(a);
    k = (k + 1) & 255;
  }
}

}  // namespace

BENCHMARK(BM_JointAngles_two_carriers);
BENCHMARK(BM_Pipeline_two_carriers);
BENCHMARK(BM_JointAngles_calibrated);
BENCHMARK(BM_Pipeline_calibrated);
