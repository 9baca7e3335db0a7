// Tests core/calibration/functional.cpp: SCoRE and SARA on simulated trials in which both carriers
// move, the carriers sit at arbitrary offsets and orientations on their bones, and (for the noise
// tests) each carrier's pose is fitted from noisy markers with fitRigid, as the tracker pipeline
// does.
#include "core/calibration/functional.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

constexpr int kFrames = 600;  // 10 s at 60 Hz
// Vicra-class marker noise: 0.25 mm 3D RMS, i.e. 0.25/√3 mm per axis.
const double kNoise3dRms = 0.25;

// Marker layouts (carrier frame, mm), 3–4 markers about 100 mm across.
const std::vector<Eigen::Vector3d> kProximalMarkers = {
    {0, 0, 0}, {110, 0, 0}, {35, 85, 0}, {60, 30, 45}};
const std::vector<Eigen::Vector3d> kDistalMarkers = {
    {0, 0, 0}, {90, 15, 0}, {20, -75, 15}, {55, -25, 50}};

struct Trial {
  std::vector<PoseSample> proximal, distal;
  Eigen::Vector3d centre_p, centre_d;  // the joint centre in each carrier frame
  Eigen::Vector3d axis_p, axis_d;      // the rotation axis of a hinge trial, each carrier frame
};

enum class Motion { Circles, StarArc, Hinge, NearHinge };

// Joint rotation (distal bone relative to proximal) at t ∈ [0, 1], as a rotation vector in the
// joint frame (hinge axis = x); `range_deg` is the full range covered.
Eigen::Vector3d jointRotation(Motion motion, double t, double range_deg) {
  const double a = 0.5 * range_deg * kRadPerDeg;
  switch (motion) {
    case Motion::Circles: {  // three circles of the limb, a little axial twist
      const double phi = 2 * kPi * 3 * t;
      return {a * std::cos(phi), a * std::sin(phi), 0.05 * a * std::sin(5 * phi)};
    }
    case Motion::StarArc: {  // five arcs through the neutral pose, 36° apart
      const double arc = std::min(std::floor(t * 5), 4.0);
      const double psi = arc * kPi / 5;
      const double theta = a * std::sin(2 * kPi * (t * 5 - arc));
      return {theta * std::cos(psi), theta * std::sin(psi), 0};
    }
    case Motion::Hinge:  // two flexion–extension cycles from 0 to the full range
      return {a * (1 - std::cos(2 * kPi * 2 * t)), 0, 0};
    case Motion::NearHinge:  // the same with a ±1° wobble about a second axis
      return {a * (1 - std::cos(2 * kPi * 2 * t)), kRadPerDeg * std::sin(2 * kPi * 5 * t), 0};
  }
  return Eigen::Vector3d::Zero();
}

PoseSample noisyPose(const PoseSample& truth, const std::vector<Eigen::Vector3d>& model,
                     std::mt19937& rng, double noise_3d_rms) {
  std::normal_distribution<double> g(0, noise_3d_rms / std::sqrt(3.0));
  std::vector<Eigen::Vector3d> measured;
  for (const auto& m : model)
    measured.push_back(truth.R * m + truth.o_mm + Eigen::Vector3d(g(rng), g(rng), g(rng)));
  const RigidFit fit = fitRigid(model, measured);
  REQUIRE(fit.ok);
  return {fit.R, fit.t};
}

// The proximal carrier wanders (±6°, ±40 mm) in tracker coordinates; the distal carrier follows
// the joint rotation about the centre. noise_3d_rms > 0: poses fitted from noisy markers.
Trial simulate(Motion motion, double range_deg, unsigned seed, double noise_3d_rms = 0,
               int frames = kFrames) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Trial tr;
  tr.centre_p = Eigen::Vector3d(60, -140, 80) + 20 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  tr.centre_d = Eigen::Vector3d(-30, 260, -40) + 20 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Eigen::Matrix3d joint = test::randomRotation(rng);   // joint frame in the proximal carrier
  const Eigen::Matrix3d offset = test::randomRotation(rng);  // distal carrier on its bone
  const Eigen::Matrix3d base = test::randomRotation(rng);    // proximal carrier in the tracker
  const Eigen::Vector3d origin(150 * u(rng), 100 * u(rng), -1500 + 200 * u(rng));
  tr.axis_p = joint.col(0);
  tr.axis_d = offset.transpose() * tr.axis_p;
  for (int i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i) / (frames - 1);
    PoseSample p;
    p.R = base *
          expSO3(6 * kRadPerDeg *
                 Eigen::Vector3d(std::sin(2 * kPi * t), std::sin(3 * kPi * t), std::cos(kPi * t)));
    p.o_mm = origin + 40 * Eigen::Vector3d(std::sin(kPi * t), std::cos(2 * kPi * t), t);
    const Eigen::Matrix3d J = joint * expSO3(jointRotation(motion, t, range_deg)) *
                              joint.transpose();  // in the proximal carrier frame
    PoseSample d;
    d.R = p.R * J * offset;
    d.o_mm = p.R * tr.centre_p + p.o_mm - d.R * tr.centre_d;
    if (noise_3d_rms > 0) {
      p = noisyPose(p, kProximalMarkers, rng, noise_3d_rms);
      d = noisyPose(d, kDistalMarkers, rng, noise_3d_rms);
    }
    tr.proximal.push_back(p);
    tr.distal.push_back(d);
  }
  return tr;
}

// Angle (deg) between two lines, i.e. up to sign; atan2 keeps precision near 0.
double lineAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * kDegPerRad;
}

double distanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& on_line,
                      const Eigen::Vector3d& direction) {
  return (x - on_line).cross(direction.normalized()).norm();
}

std::string refusal(const Trial& tr, bool sara, const FunctionalLimits& limits = {}) {
  try {
    if (sara)
      solveSara(tr.proximal, tr.distal, limits);
    else
      solveScore(tr.proximal, tr.distal, limits);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "(not refused)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

TEST_CASE("motionSpanDeg measures the relative rotation only") {
  const Trial hinge = simulate(Motion::Hinge, 45, 1);
  CHECK(motionSpanDeg(hinge.proximal, hinge.distal) == doctest::Approx(45).epsilon(0.002));
  const Trial circles = simulate(Motion::Circles, 30, 2);
  CHECK(motionSpanDeg(circles.proximal, circles.distal) == doctest::Approx(30).epsilon(0.01));

  // Moving the tracker (both carriers together) changes nothing.
  Trial moved = circles;
  const Eigen::Matrix3d G = expSO3({0.4, -1.1, 2.0});
  for (auto* poses : {&moved.proximal, &moved.distal})
    for (auto& p : *poses) p = {G * p.R, G * p.o_mm + Eigen::Vector3d(300, -20, 40)};
  CHECK(motionSpanDeg(moved.proximal, moved.distal) ==
        doctest::Approx(motionSpanDeg(circles.proximal, circles.distal)).epsilon(1e-9));

  CHECK(motionSpanDeg({}, {}) == 0.0);
  CHECK_THROWS_AS(motionSpanDeg(hinge.proximal, std::span(hinge.distal).first(10)),
                  CalibrationError);
}

TEST_CASE("SCoRE recovers the centre exactly from noise-free poses, both carriers moving") {
  for (Motion motion : {Motion::Circles, Motion::StarArc}) {
    for (unsigned seed = 10; seed < 15; ++seed) {
      const Trial tr = simulate(motion, 45, seed);
      const ScoreResult r = solveScore(tr.proximal, tr.distal);
      CHECK((r.centre_proximal_mm - tr.centre_p).norm() < 1e-6);
      CHECK((r.centre_distal_mm - tr.centre_d).norm() < 1e-6);
      CHECK(r.gap_rms_mm < 1e-6);
      CHECK(r.gap_max_mm < 1e-6);
      CHECK(r.gap_max_mm >= r.gap_rms_mm);
      CHECK(r.singular_ratio > 0.01);
      CHECK(r.singular_ratio <= 1.0);
      CHECK(r.motion_deg == doctest::Approx(45).epsilon(0.02));
      CHECK(r.frames == kFrames);
    }
  }
}

TEST_CASE("SCoRE does not depend on the tracker frame, the frame order or which side is which") {
  const Trial tr = simulate(Motion::StarArc, 40, 21);
  const ScoreResult ref = solveScore(tr.proximal, tr.distal);

  Trial moved = tr;
  const Eigen::Matrix3d G = expSO3({-2.0, 0.3, 0.9});
  for (auto* poses : {&moved.proximal, &moved.distal})
    for (auto& p : *poses) p = {G * p.R, G * p.o_mm + Eigen::Vector3d(-800, 450, 1200)};
  const ScoreResult r_moved = solveScore(moved.proximal, moved.distal);
  CHECK((r_moved.centre_proximal_mm - ref.centre_proximal_mm).norm() < 1e-6);
  CHECK((r_moved.centre_distal_mm - ref.centre_distal_mm).norm() < 1e-6);

  Trial reversed = tr;
  std::reverse(reversed.proximal.begin(), reversed.proximal.end());
  std::reverse(reversed.distal.begin(), reversed.distal.end());
  const ScoreResult r_rev = solveScore(reversed.proximal, reversed.distal);
  CHECK((r_rev.centre_proximal_mm - ref.centre_proximal_mm).norm() < 1e-6);

  const ScoreResult r_swap = solveScore(tr.distal, tr.proximal);
  CHECK((r_swap.centre_proximal_mm - tr.centre_d).norm() < 1e-6);
  CHECK((r_swap.centre_distal_mm - tr.centre_p).norm() < 1e-6);
}

TEST_CASE("SARA recovers the axis exactly from noise-free poses, both carriers moving") {
  for (unsigned seed = 30; seed < 36; ++seed) {
    const Trial tr = simulate(Motion::Hinge, 45, seed);
    const SaraResult r = solveSara(tr.proximal, tr.distal);
    CHECK(lineAngleDeg(r.axis_proximal, tr.axis_p) < 1e-6);
    CHECK(lineAngleDeg(r.axis_distal, tr.axis_d) < 1e-6);
    CHECK(r.axis_proximal.norm() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.axis_distal.norm() == doctest::Approx(1.0).epsilon(1e-12));
    // The point lies on the axis and is the same point seen from both carriers.
    CHECK(distanceToLine(r.point_proximal_mm, tr.centre_p, tr.axis_p) < 1e-6);
    CHECK(distanceToLine(r.point_distal_mm, tr.centre_d, tr.axis_d) < 1e-6);
    for (std::size_t i = 0; i < tr.proximal.size(); i += 97) {
      const PoseSample& p = tr.proximal[i];
      const PoseSample& d = tr.distal[i];
      CHECK((p.R * r.point_proximal_mm + p.o_mm - d.R * r.point_distal_mm - d.o_mm).norm() < 1e-6);
      // Both axes come out with the same sign: they are one line in the tracker.
      CHECK((p.R * r.axis_proximal - d.R * r.axis_distal).norm() < 1e-9);
    }
    CHECK(r.quality < 1e-9);
    CHECK(r.motion_deg == doctest::Approx(45).epsilon(0.002));
    CHECK(r.frames == kFrames);
  }
}

TEST_CASE("SARA's axis is independent of the tracker frame and of the side (up to sign)") {
  const Trial tr = simulate(Motion::Hinge, 60, 41);
  const SaraResult ref = solveSara(tr.proximal, tr.distal);
  Trial moved = tr;
  const Eigen::Matrix3d G = expSO3({1.5, 2.5, -0.2});
  for (auto* poses : {&moved.proximal, &moved.distal})
    for (auto& p : *poses) p = {G * p.R, G * p.o_mm + Eigen::Vector3d(10, 900, -300)};
  const SaraResult r_moved = solveSara(moved.proximal, moved.distal);
  CHECK(lineAngleDeg(r_moved.axis_proximal, ref.axis_proximal) < 1e-6);
  CHECK(distanceToLine(r_moved.point_proximal_mm, tr.centre_p, tr.axis_p) < 1e-6);

  const SaraResult r_swap = solveSara(tr.distal, tr.proximal);
  CHECK(lineAngleDeg(r_swap.axis_proximal, tr.axis_d) < 1e-6);
  CHECK(lineAngleDeg(r_swap.axis_distal, tr.axis_p) < 1e-6);
  CHECK(std::abs(r_swap.axis_proximal.dot(ref.axis_distal)) == doctest::Approx(1.0));
}

TEST_CASE("SCoRE centre within 3 mm and SARA axis within 1° with 0.25 mm marker noise, 45° range") {
  double worst_centre = 0, worst_gap = 0, worst_axis = 0, worst_point = 0, worst_quality = 0;
  for (unsigned seed = 100; seed < 120; ++seed) {
    const Motion motion = seed % 2 ? Motion::StarArc : Motion::Circles;
    const Trial ball = simulate(motion, 45, seed, kNoise3dRms);
    const ScoreResult s = solveScore(ball.proximal, ball.distal);
    worst_centre = std::max({worst_centre, (s.centre_proximal_mm - ball.centre_p).norm(),
                             (s.centre_distal_mm - ball.centre_d).norm()});
    worst_gap = std::max(worst_gap, s.gap_rms_mm);

    const Trial hinge = simulate(Motion::Hinge, 45, seed + 1000, kNoise3dRms);
    const SaraResult h = solveSara(hinge.proximal, hinge.distal);
    worst_axis = std::max({worst_axis, lineAngleDeg(h.axis_proximal, hinge.axis_p),
                           lineAngleDeg(h.axis_distal, hinge.axis_d)});
    worst_point =
        std::max(worst_point, distanceToLine(h.point_proximal_mm, hinge.centre_p, hinge.axis_p));
    worst_quality = std::max(worst_quality, h.quality);
  }
  MESSAGE("0.25 mm 3D RMS, 45°, 20 trials: SCoRE worst centre "
          << worst_centre << " mm (gap RMS " << worst_gap << " mm); SARA worst axis " << worst_axis
          << "°, point off the axis " << worst_point << " mm, quality " << worst_quality);
  CHECK(worst_centre < 3.0);
  CHECK(worst_gap < 1.5);
  CHECK(worst_axis < 1.0);
  CHECK(worst_point < 3.0);
  CHECK(worst_quality < 0.05);
}

TEST_CASE("refused: mismatched lengths, too few frames, non-finite or non-rotation poses") {
  const Trial tr = simulate(Motion::Circles, 45, 50);
  Trial shorter = tr;
  shorter.distal.pop_back();
  for (bool sara : {false, true}) {
    const std::string msg = refusal(shorter, sara);
    CHECK_MESSAGE(contains(msg, "600 proximal poses but 599 distal"), msg);
  }

  const Trial few = simulate(Motion::Circles, 45, 51, 0, 20);
  CHECK_MESSAGE(contains(refusal(few, false), "20 frames; SCoRE needs at least 30"),
                refusal(few, false));
  CHECK_MESSAGE(contains(refusal(few, true), "20 frames; SARA needs at least 30"),
                refusal(few, true));
  FunctionalLimits lax;
  lax.min_frames = 10;
  CHECK_NOTHROW(solveScore(few.proximal, few.distal, lax));

  Trial nan = tr;
  nan.distal[17].o_mm.y() = std::nan("");
  CHECK(contains(refusal(nan, false), "frame 17 of the distal carrier has a non-finite pose"));
  Trial scaled = tr;
  scaled.proximal[3].R *= 1.01;
  CHECK(contains(refusal(scaled, true), "frame 3 of the proximal carrier is not a rotation"));
}

TEST_CASE("refused: too little motion, with the measured span and the limit") {
  const Trial small = simulate(Motion::Circles, 8, 60);
  const double span = motionSpanDeg(small.proximal, small.distal);
  CHECK(span == doctest::Approx(8).epsilon(0.01));
  const std::string score = refusal(small, false);
  CHECK_MESSAGE(contains(score, "turned through " + fixed1(span) + "°; SCoRE needs at least 20°"),
                score);
  const Trial small_hinge = simulate(Motion::Hinge, 12, 61);
  const std::string sara = refusal(small_hinge, true);
  CHECK_MESSAGE(contains(sara, "turned through 12.0°; SARA needs at least 20°"), sara);
}

TEST_CASE("refused: SCoRE on a single-axis (hinge) motion, also with marker noise") {
  const Trial hinge = simulate(Motion::Hinge, 60, 70);
  const std::string msg = refusal(hinge, false);
  CHECK_MESSAGE(contains(msg, "s_min/s_max = "), msg);
  CHECK(contains(msg, "(limit 0.02)"));
  CHECK(contains(msg, "hinge-like motion cannot locate a ball-joint centre"));
  CHECK(contains(msg, "two axes"));
  // Noise lifts s_min off zero (≈ 0.002 at 0.25 mm) while the centre is off by tens of mm.
  for (unsigned seed = 71; seed < 76; ++seed) {
    for (Motion motion : {Motion::Hinge, Motion::NearHinge}) {
      const std::string noisy = refusal(simulate(motion, 60, seed, kNoise3dRms), false);
      CHECK_MESSAGE(contains(noisy, "a hinge-like motion cannot locate"), noisy);
    }
  }
}

TEST_CASE("SCoRE accepts a noisy star-arc or circles just above the 20° motion limit") {
  for (unsigned seed = 90; seed < 96; ++seed) {
    const Trial tr = simulate(seed % 2 ? Motion::StarArc : Motion::Circles, 22, seed, kNoise3dRms);
    const ScoreResult r = solveScore(tr.proximal, tr.distal);
    CHECK(r.singular_ratio > 0.03);
    CHECK((r.centre_proximal_mm - tr.centre_p).norm() < 3.0);
  }
}

TEST_CASE("refused: SARA on a spherical motion, and an undetermined axis") {
  const Trial ball = simulate(Motion::Circles, 45, 80);
  const std::string msg = refusal(ball, true);
  // Two equal axes of motion: s5 = s6 = s4/√2, so s6/(s4+s5) = 1/(1+√2) ≈ 0.41.
  CHECK_MESSAGE(contains(msg, "not a hinge movement: SARA quality s6/(s4+s5) = 0.41 (limit 0.25)"),
                msg);
  const Trial noisy_ball = simulate(Motion::StarArc, 45, 81, kNoise3dRms);
  CHECK(contains(refusal(noisy_ball, true), "not a hinge movement"));

  FunctionalLimits strict;
  strict.min_sara_s5_ratio = 0.5;  // s5/s1 of a 45° hinge is ≈ 0.16
  const Trial hinge = simulate(Motion::Hinge, 45, 82);
  const std::string undetermined = refusal(hinge, true, strict);
  CHECK_MESSAGE(contains(undetermined, "SARA axis not determined: s5/s1 = 0.1"), undetermined);
  CHECK(contains(undetermined, "(limit 0.5)"));
}
