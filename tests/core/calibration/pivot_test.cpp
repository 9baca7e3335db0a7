// Tests core/calibration/pivot.cpp: pivot calibration of a pointer whose poses are simulated
// exactly, or fitted with fitRigid from noisy markers as the tracker pipeline does.
#include "core/calibration/pivot.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rigid_fit.h"
#include "core/geometry/rotation.h"
#include "core/geometry/test_points.h"

using namespace romscope;

namespace {

constexpr int kFrames = 600;      // 10 s at 60 Hz
const double kNoise3dRms = 0.25;  // Vicra-class marker noise, 0.25/√3 mm per axis

// A compact 4-marker pointer head about 120 mm across, the tip 90 mm below it on the shaft (z).
// The per-frame tip scatter (≈ rms_mm) follows Fitzpatrick's TRE: with the tip 100 mm below a
// 110 mm head it is already ≈ 0.33 mm at this noise.
const std::vector<Eigen::Vector3d> kPointerMarkers = {
    {-60, -25, 0}, {60, -30, 0}, {10, 65, 0}, {0, 10, 45}};
const Eigen::Vector3d kTip(3, -2, -90);

enum class Sweep { Cone, OneAxis, Box };

// Pointer rotation (pointer frame) at t ∈ [0, 1] with the tip held in the divot; `deg` sizes it.
Eigen::Vector3d pointerRotation(Sweep sweep, double t, double deg) {
  const double a = deg * kRadPerDeg;
  const double phi = 2 * kPi * 4 * t;
  // Triangle wave in [−1, 1]: a uniform sweep.
  auto tri = [](double x) { return 2 * std::abs(2 * (x - std::floor(x + 0.5))) - 1; };
  switch (sweep) {
    case Sweep::Cone:  // tilted by `deg` and circled four times, twisting about the shaft
      return {a * std::cos(phi), a * std::sin(phi), 0.8 * a * std::sin(3 * phi)};
    case Sweep::OneAxis:  // rocked ±deg about one axis
      return {a * std::sin(phi), 0, 0};
    case Sweep::Box:  // uniform ±deg about x and independently uniform ±deg/3 about y
      return {a * tri(7.3 * t), a / 3 * tri(11.9 * t), 0};
  }
  return Eigen::Vector3d::Zero();
}

struct PivotTrial {
  std::vector<PoseSample> poses;
  Eigen::Vector3d pivot;
};

PivotTrial simulate(Sweep sweep, double deg, unsigned seed, double noise_3d_rms = 0,
                    int frames = kFrames) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, noise_3d_rms / std::sqrt(3.0));
  const Eigen::Matrix3d base = test::randomRotation(rng);
  PivotTrial tr;
  tr.pivot = Eigen::Vector3d(200 * u(rng), 150 * u(rng), -1400 + 200 * u(rng));
  for (int i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i) / (frames - 1);
    PoseSample p;
    p.R = base * expSO3(pointerRotation(sweep, t, deg));
    p.o_mm = tr.pivot - p.R * kTip;
    if (noise_3d_rms > 0) {
      std::vector<Eigen::Vector3d> measured;
      for (const auto& m : kPointerMarkers)
        measured.push_back(p.R * m + p.o_mm + Eigen::Vector3d(g(rng), g(rng), g(rng)));
      const RigidFit fit = fitRigid(kPointerMarkers, measured);
      REQUIRE(fit.ok);
      p = {fit.R, fit.t};
    }
    tr.poses.push_back(p);
  }
  return tr;
}

std::string refusal(const std::vector<PoseSample>& poses, const PivotLimits& limits = {}) {
  try {
    solvePivot(poses, limits);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "(not refused)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("pivot calibration is exact on noise-free poses") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const PivotTrial tr = simulate(Sweep::Cone, 25, seed);
    const PivotResult r = solvePivot(tr.poses);
    CHECK((r.tip_mm - kTip).norm() < 1e-6);
    CHECK((r.pivot_mm - tr.pivot).norm() < 1e-6);
    CHECK(r.rms_mm < 1e-9);
    CHECK(r.max_mm < 1e-9);
    CHECK(r.frames == kFrames);
    CHECK(r.rejected == 0);
    // Tilts of ±25° about two axes: rotation vectors on a circle of radius 25°, σ₂ ≈ 25°/√2.
    CHECK(r.rotation_deg == doctest::Approx(2 * std::sqrt(3.0) * 25 / std::sqrt(2.0)).epsilon(0.1));
  }
}

TEST_CASE("rotation_deg reads as the range of a uniform sweep about the second axis") {
  // ±30° about x and ±10° about y (uniform, independent): the second axis spans 20°.
  const PivotTrial tr = simulate(Sweep::Box, 30, 7);
  const PivotResult r = solvePivot(tr.poses);
  CHECK(r.rotation_deg == doctest::Approx(20).epsilon(0.05));
  CHECK((r.tip_mm - kTip).norm() < 1e-6);
}

TEST_CASE("pivot calibration does not depend on the tracker frame") {
  const PivotTrial tr = simulate(Sweep::Cone, 20, 11);
  const PivotResult ref = solvePivot(tr.poses);
  const Eigen::Matrix3d G = expSO3({0.7, -2.2, 1.1});
  const Eigen::Vector3d shift(-400, 250, 900);
  std::vector<PoseSample> moved = tr.poses;
  for (auto& p : moved) p = {G * p.R, G * p.o_mm + shift};
  const PivotResult r = solvePivot(moved);
  CHECK((r.tip_mm - ref.tip_mm).norm() < 1e-6);
  CHECK((r.pivot_mm - (G * ref.pivot_mm + shift)).norm() < 1e-6);
  CHECK(r.rotation_deg == doctest::Approx(ref.rotation_deg).epsilon(1e-9));
}

TEST_CASE("pivot RMS under 0.3 mm and the tip within 0.5 mm with 0.25 mm marker noise") {
  double worst_rms = 0, worst_tip = 0, worst_pivot = 0;
  int rejected = 0;
  for (unsigned seed = 100; seed < 120; ++seed) {
    const PivotTrial tr = simulate(Sweep::Cone, 25, seed, kNoise3dRms);
    const PivotResult r = solvePivot(tr.poses);
    worst_rms = std::max(worst_rms, r.rms_mm);
    worst_tip = std::max(worst_tip, (r.tip_mm - kTip).norm());
    worst_pivot = std::max(worst_pivot, (r.pivot_mm - tr.pivot).norm());
    rejected += r.rejected;
    CHECK(r.max_mm >= r.rms_mm);
    CHECK(r.frames + r.rejected == kFrames);
  }
  MESSAGE("0.25 mm 3D RMS, ±25° cone, 20 trials: worst RMS "
          << worst_rms << " mm, tip " << worst_tip << " mm, pivot " << worst_pivot << " mm, "
          << rejected << " frames rejected in all");
  CHECK(worst_rms < 0.3);
  CHECK(worst_tip < 0.5);
  CHECK(worst_pivot < 0.5);
  CHECK(rejected < 20);  // Gaussian noise almost never exceeds 3× the 3D RMS
}

TEST_CASE("outlier frames beyond 3 SD are rejected once and the system solved again") {
  PivotTrial tr = simulate(Sweep::Cone, 25, 200, kNoise3dRms);
  const PivotResult clean = solvePivot(tr.poses);
  for (int i : {40, 41, 300})
    tr.poses[static_cast<std::size_t>(i)].o_mm += Eigen::Vector3d(0, 8, 6);
  const PivotResult r = solvePivot(tr.poses);
  CHECK(r.rejected >= 3);
  CHECK(r.frames == kFrames - r.rejected);
  CHECK(r.rms_mm < 0.3);
  CHECK(r.max_mm < 1.5);  // the 10 mm frames are gone
  CHECK((r.tip_mm - clean.tip_mm).norm() < 0.05);
  CHECK((r.tip_mm - kTip).norm() < 0.5);
}

TEST_CASE("refused: too few frames, with the count and the limit") {
  const PivotTrial few = simulate(Sweep::Cone, 25, 300, 0, 20);
  const std::string msg = refusal(few.poses);
  CHECK_MESSAGE(contains(msg, "20 frames; at least 30 are needed"), msg);
  PivotLimits lax;
  lax.min_frames = 10;
  CHECK_NOTHROW(solvePivot(few.poses, lax));

  // Outlier rejection that leaves too few frames is refused as well.
  PivotTrial thirty = simulate(Sweep::Cone, 25, 301, kNoise3dRms, 30);
  thirty.poses[5].o_mm.x() += 20;
  const std::string after = refusal(thirty.poses);
  CHECK_MESSAGE(contains(after, "29 frames left after outlier rejection; at least 30"), after);
}

TEST_CASE("refused: rotation about one axis only, or too little rotation") {
  const PivotTrial rocked = simulate(Sweep::OneAxis, 30, 400);
  const std::string msg = refusal(rocked.poses);
  CHECK_MESSAGE(contains(msg, "turned through 0.0° about its second axis"), msg);
  CHECK(contains(msg, "at least 15° about two axes"));
  CHECK(contains(msg, "single rotation axis"));

  const PivotTrial noisy_rocked = simulate(Sweep::OneAxis, 30, 401, kNoise3dRms);
  CHECK(contains(refusal(noisy_rocked.poses), "about its second axis; at least 15°"));

  // ±12° about x, ±4° about y: 8° about the second axis.
  const PivotTrial small = simulate(Sweep::Box, 12, 402);
  const std::string small_msg = refusal(small.poses);
  CHECK_MESSAGE(contains(small_msg, "turned through 8."), small_msg);
  PivotLimits lax;
  lax.min_rotation_deg = 5;
  CHECK_NOTHROW(solvePivot(small.poses, lax));
}

TEST_CASE("refused: non-finite or non-rotation poses") {
  PivotTrial tr = simulate(Sweep::Cone, 25, 500);
  tr.poses[12].R(1, 1) = std::nan("");
  CHECK(contains(refusal(tr.poses), "pointer frame 12 has a non-finite pose"));
  tr = simulate(Sweep::Cone, 25, 501);
  tr.poses[3].R.col(2) *= -1;  // a reflection
  CHECK(contains(refusal(tr.poses), "pointer frame 3 is not a rotation"));
}
