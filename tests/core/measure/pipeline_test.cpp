// Tests core/measure/pipeline.cpp, neutral.cpp and rom.cpp.
#include "core/measure/pipeline.h"

#include <random>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"

using namespace romscope;

namespace {

const CarrierDefinition kDistal{"distal", {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}}};
const CarrierDefinition kProximal{"proximal", {{0, 0, 0}, {0, 70, 0}, {-40, 20, 30}, {30, 40, 10}}};

// Observation of a carrier whose carrier frame is C and marker 1 at o, with optional noise.
CarrierObservation observe(const CarrierDefinition& def, const Eigen::Matrix3d& C,
                           const Eigen::Vector3d& o, double sigma = 0,
                           std::mt19937* rng = nullptr) {
  const Eigen::Matrix3d W = C * carrierFrame(def.markers_mm)->transpose();
  CarrierObservation obs;
  obs.count = static_cast<int>(def.markers_mm.size());
  std::normal_distribution<double> n(0, sigma > 0 ? sigma : 1);
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
    obs.position_mm[i] = W * (def.markers_mm[i] - def.markers_mm[0]) + o;
    if (sigma > 0) obs.position_mm[i] += Eigen::Vector3d(n(*rng), n(*rng), n(*rng));
    obs.visible[i] = true;
  }
  return obs;
}

Eigen::Matrix3d about(int axis, double deg) {
  return axisRotation(axis, deg * kRadPerDeg);
}

const Eigen::Matrix3d kMount =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
const Eigen::Vector3d kWhere(50, -80, -1500);

}  // namespace

TEST_CASE("single carrier: R = C0^T C(t) decomposed in the configured sequence") {
  PipelineConfig cfg;
  cfg.sequence = *parseEulerSequence("ZYX");
  cfg.distal = kDistal;
  MeasurementPipeline p(cfg);
  p.beginNeutral();
  for (int k = 0; k < 5; ++k) CHECK(p.addNeutral(observe(kDistal, kMount, kWhere)));
  REQUIRE(p.finishNeutral());
  const Eigen::Vector3d truth(35, -20, 70);
  const Eigen::Matrix3d R = composeEuler(cfg.sequence, truth * kRadPerDeg);
  const AngleFrame a =
      p.process(observe(kDistal, kMount * R, kWhere + Eigen::Vector3d(10, 0, 0)), nullptr, 7, 0.1);
  REQUIRE(a.valid);
  CHECK((a.raw_deg - truth).norm() < 1e-9);
  CHECK(a.residual_distal_mm < 1e-9);
  CHECK(a.visible_distal == 4);
  CHECK(p.rom().extents()[0].max_frame == 7);
}

TEST_CASE("a carrier with fewer than three visible markers makes the frame invalid") {
  PipelineConfig cfg;
  cfg.sequence = *parseEulerSequence("ZXY");
  cfg.distal = kDistal;
  MeasurementPipeline p(cfg);
  CarrierObservation obs = observe(kDistal, kMount, kWhere);
  CHECK_FALSE(p.process(obs, nullptr).valid);  // no neutral yet
  p.beginNeutral();
  p.addNeutral(obs);
  p.finishNeutral();
  obs.visible[0] = false;
  const AngleFrame three = p.process(obs, nullptr);
  CHECK(three.valid);  // 4-marker carrier with 3 left
  CHECK(three.visible_distal == 3);
  obs.visible[1] = false;
  const AngleFrame two = p.process(obs, nullptr);
  CHECK_FALSE(two.valid);
  CHECK(two.visible_distal == 2);
  CHECK(p.rom().samples() == 1);  // invalid frames do not enter the ROM
}

TEST_CASE("two carriers: a common motion of both segments gives no joint angle") {
  PipelineConfig cfg;
  cfg.preset = jointPreset(Joint::Knee, Side::Right);
  cfg.distal = kDistal;
  cfg.proximal = kProximal;
  MeasurementPipeline p(cfg);
  p.beginNeutral();
  const Eigen::Matrix3d thigh = kMount,
                        shank = kMount * about(1, 10);  // carriers need not be parallel
  const CarrierObservation thigh0 = observe(kProximal, thigh, kWhere);
  CHECK(p.addNeutral(observe(kDistal, shank, kWhere), &thigh0));
  REQUIRE(p.finishNeutral());
  // the whole leg turns 40° (subject turns), the knee flexes 60° (tibia about femoral −Z)
  const Eigen::Matrix3d body = about(1, 40) * about(0, 15);
  const Eigen::Matrix3d flex = about(2, -60);
  const auto prox = observe(kProximal, body * thigh, kWhere);
  // distal frame relative to its neutral pose, expressed in the proximal frame: Cd =
  // Cp·(Cp0ᵀ·Cd0)·R
  const auto dist = observe(kDistal, body * thigh * (thigh.transpose() * shank) * flex, kWhere);
  const AngleFrame a = p.process(dist, &prox);
  REQUIRE(a.valid);
  CHECK(a.clinical_deg[0] == doctest::Approx(60));
  CHECK(std::abs(a.clinical_deg[1]) < 1e-9);
  CHECK(std::abs(a.clinical_deg[2]) < 1e-9);
  CHECK(a.visible_proximal == 4);
  const AngleFrame none = p.process(observe(kDistal, body * shank, kWhere), &prox);
  CHECK(none.clinical_deg.norm() < 1e-9);
}

TEST_CASE("neutral capture averages a noisy still window and measures stillness") {
  std::mt19937 rng(3);
  NeutralAccumulator acc;
  const Eigen::Matrix3d truth = kMount;
  for (int k = 0; k < 60; ++k)
    acc.add(truth * expSO3(Eigen::Vector3d::Random() * 0.002), Eigen::Matrix3d::Identity() * 1e-6);
  const NeutralPose n = acc.result();
  CHECK(n.frames == 60);
  CHECK(rotationAngleBetween(n.frame, truth) < 0.001);
  CHECK(n.stillness_deg < 0.2);
  CHECK(n.covariance(0, 0) == doctest::Approx(1e-6 / 60));
  acc.add(truth * about(2, 5), Eigen::Matrix3d::Zero());
  CHECK(acc.result().stillness_deg > 4.5);
}

TEST_CASE("predicted SD matches Monte Carlo in two-carrier mode (neutral included)") {
  PipelineConfig cfg;
  cfg.preset = jointPreset(Joint::Elbow, Side::Left);
  cfg.distal = kDistal;
  cfg.proximal = kProximal;
  cfg.marker_sigma_mm = 0.2;
  std::mt19937 rng(21);
  const Eigen::Matrix3d Cp = kMount, Cd = kMount * about(2, 70) * about(1, -20);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero(), predicted;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    MeasurementPipeline p(cfg);
    p.beginNeutral();
    for (int k = 0; k < 4; ++k) {
      const auto prox = observe(kProximal, kMount, kWhere, 0.2, &rng);
      p.addNeutral(observe(kDistal, kMount, kWhere, 0.2, &rng), &prox);
    }
    p.finishNeutral();
    const auto prox = observe(kProximal, Cp, kWhere, 0.2, &rng);
    const AngleFrame a = p.process(observe(kDistal, Cd, kWhere, 0.2, &rng), &prox);
    sum += a.clinical_deg;
    sum2 += a.clinical_deg.cwiseProduct(a.clinical_deg);
    predicted = a.sd_deg;
  }
  const Eigen::Vector3d mean = sum / trials;
  const Eigen::Vector3d sd = (sum2 / trials - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int k = 0; k < 3; ++k) CHECK(sd[k] == doctest::Approx(predicted[k]).epsilon(0.08));
}

TEST_CASE("gimbal lock is flagged and a3 set to zero") {
  PipelineConfig cfg;
  cfg.sequence = *parseEulerSequence("ZYX");
  cfg.distal = kDistal;
  MeasurementPipeline p(cfg);
  p.beginNeutral();
  p.addNeutral(observe(kDistal, kMount, kWhere));
  p.finishNeutral();
  const AngleFrame a = p.process(observe(kDistal, kMount * about(1, 90), kWhere), nullptr);
  CHECK(a.gimbal_lock);
  CHECK(a.raw_deg[2] == 0.0);
  CHECK(std::isinf(a.sd_deg[0]));
  const AngleFrame b = p.process(observe(kDistal, kMount * about(1, 80), kWhere), nullptr);
  CHECK_FALSE(b.gimbal_lock);
  CHECK(b.gimbal_margin_deg == doctest::Approx(10));
}

TEST_CASE("ROM capture keeps min and max with where they occurred") {
  RomCapture rom;
  rom.add({10, 0, 0}, 1, 0.0);
  rom.add({-5, 2, 0}, 2, 0.5);
  rom.add({30, 1, std::nan("")}, 3, 1.0);
  CHECK(rom.extents()[0].min_deg == -5);
  CHECK(rom.extents()[0].min_frame == 2);
  CHECK(rom.extents()[0].max_deg == 30);
  CHECK(rom.extents()[0].max_time_s == 1.0);
  CHECK(rom.extents()[0].range_deg() == 35);
  CHECK(rom.extents()[2].max_deg == 0);
  CHECK(rom.samples() == 3);
}

TEST_CASE("the Gauss-Newton solver gives the same angles through the pipeline") {
  PipelineConfig a, b;
  a.sequence = b.sequence = *parseEulerSequence("ZXY");
  a.distal = b.distal = kDistal;
  b.solver = FitSolver::GaussNewton;
  MeasurementPipeline pa(a), pb(b);
  std::mt19937 rng(5);
  for (auto* p : {&pa, &pb}) p->beginNeutral();
  for (int k = 0; k < 10; ++k) {
    const auto obs = observe(kDistal, kMount, kWhere, 0.15, &rng);
    pa.addNeutral(obs);
    pb.addNeutral(obs);
  }
  pa.finishNeutral();
  pb.finishNeutral();
  for (int k = 0; k < 50; ++k) {
    const auto obs =
        observe(kDistal, kMount * about(2, 3.0 * k) * about(0, 10), kWhere, 0.15, &rng);
    CHECK((pa.process(obs, nullptr).raw_deg - pb.process(obs, nullptr).raw_deg).norm() < 1e-9);
  }
}
