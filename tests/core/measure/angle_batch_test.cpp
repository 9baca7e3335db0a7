// processTrialAngles (core/measure/angle_batch.h) on several threads and small blocks gives what
// the pipeline gives frame by frame: the same CSV rows byte for byte, the same valid and flagged
// counts, and the same ROM, including which frame an extreme reached twice is credited to.
#include "core/measure/angle_batch.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "core/measure/angle_csv.h"
#include "core/measure/trial_setup.h"

using namespace romscope;

namespace {

const std::vector<Eigen::Vector3d> kThigh{{0, 0, 0}, {90, 0, 0}, {25, 70, 0}, {55, 25, 40}};
const std::vector<Eigen::Vector3d> kShank{{0, 0, 0}, {75, 0, 0}, {-20, 65, 0}, {35, 45, 30}};

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * kRadPerDeg, axis.normalized()).matrix();
}

// 3000 frames: still for 1 s, then a knee flexing to 90° and back (the same extremes reached
// many times), with noise, gaps and displaced markers (flagged frames).
TrcData trial() {
  TrcData t;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("thigh_" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) t.labels.push_back("shank_" + std::to_string(i));
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.1);
  for (int f = 0; f < 3000; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 60.0);
    const double knee = f < 60 ? 0.0 : std::round(45 * (1 - std::cos((f - 60) * 0.05)));
    const Eigen::Matrix3d thigh = about({1, -2, 0.5}, 40);
    const Eigen::Matrix3d shank = thigh * about({0, 0, 1}, knee);
    const Eigen::Vector3d hip(-200, 100, -1600),
        at_knee = hip + thigh * Eigen::Vector3d(0, -400, 0);
    for (int m = 0; m < 8; ++m) {
      Eigen::Vector3d p = m < 4 ? Eigen::Vector3d(thigh * kThigh[m] + hip)
                                : Eigen::Vector3d(shank * kShank[m - 4] + at_knee);
      for (int k = 0; k < 3; ++k) p[k] += f < 60 ? 0 : noise(rng);
      if (f % 97 == m) p.setConstant(std::nan(""));              // a gap
      if (f % 89 == 0 && m == 5) p += Eigen::Vector3d(6, 0, 0);  // displaced: flagged
      for (int k = 0; k < 3; ++k) t.coords_mm.push_back(p[k]);
    }
  }
  return t;
}

MeasurementPipeline pipelineWithNeutral(const TrcData& t, const std::vector<std::size_t>& dc,
                                        const std::vector<std::size_t>& pc) {
  PipelineConfig c;
  c.sequence = *parseEulerSequence("ZXY");
  c.distal = {"shank", kShank};
  c.proximal = CarrierDefinition{"thigh", kThigh};
  c.gate = FrameGate{};
  MeasurementPipeline p(c);
  p.beginNeutral();
  for (std::size_t f = 0; f < 60; ++f) {
    const auto d = observeCarrier(t, f, dc), q = observeCarrier(t, f, pc);
    p.addNeutral(d, &q);
  }
  REQUIRE(p.finishNeutral());
  return p;
}

}  // namespace

TEST_CASE("angles in blocks on several threads are the angles frame by frame") {
  const TrcData t = trial();
  const std::vector<std::size_t> pc{0, 1, 2, 3}, dc{4, 5, 6, 7};
  MeasurementPipeline serial = pipelineWithNeutral(t, dc, pc);
  std::string want;
  AngleBatchTotals want_totals;
  for (std::size_t f = 0; f < t.frameCount(); ++f) {
    const auto d = observeCarrier(t, f, dc), q = observeCarrier(t, f, pc);
    const AngleFrame a = serial.process(d, &q, t.frame_numbers[f], t.times_s[f]);
    want_totals.valid += a.valid ? 1 : 0;
    ++want_totals.reasons[static_cast<std::size_t>(a.reason)];
    appendAngleCsvRow(want, nullptr, true, t.frame_numbers[f], t.times_s[f], a);
  }
  REQUIRE(want_totals.valid > 2000);
  REQUIRE(want_totals.reasons[static_cast<std::size_t>(InvalidReason::Occluded)] +
              want_totals.reasons[static_cast<std::size_t>(InvalidReason::Residual)] +
              want_totals.reasons[static_cast<std::size_t>(InvalidReason::Distance)] >
          10);

  struct Split {
    unsigned threads;
    std::size_t block;
  };
  for (const Split split : {Split{1, 100000}, Split{2, 7}, Split{3, 500}, Split{4, 1000}}) {
    CAPTURE(split.threads);
    CAPTURE(split.block);
    MeasurementPipeline batch = pipelineWithNeutral(t, dc, pc);
    std::string got;
    const AngleBatchTotals totals =
        processTrialAngles(batch, t, {&dc, &pc}, [&](std::string_view rows) { got += rows; },
                           {split.threads, split.block});
    CHECK(got == want);
    CHECK(totals.valid == want_totals.valid);
    CHECK(totals.reasons == want_totals.reasons);
    CHECK(batch.rom().samples() == serial.rom().samples());
    for (std::size_t k = 0; k < 3; ++k) {
      const RomExtent &g = batch.rom().extents()[k], &w = serial.rom().extents()[k];
      CHECK(g.min_deg == w.min_deg);
      CHECK(g.max_deg == w.max_deg);
      CHECK(g.min_frame == w.min_frame);  // the first frame that reached it
      CHECK(g.max_frame == w.max_frame);
      CHECK(g.min_time_s == w.min_time_s);
    }
  }
}

TEST_CASE("a ROM merged from a later capture keeps the first frame of an extreme reached again") {
  RomCapture first, later, serial;
  const Eigen::Vector3d a(10, -5, std::nan("")), b(10, -7, 3), c(12, -7, 3);
  first.add(a, 1, 0.1);
  later.add(b, 2, 0.2);
  later.add(c, 3, 0.3);
  for (const auto& [v, f] : {std::pair{a, 1L}, {b, 2L}, {c, 3L}}) serial.add(v, f, f / 10.0);
  first.merge(later);
  CHECK(first.samples() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(first.extents()[k].min_frame == serial.extents()[k].min_frame);
    CHECK(first.extents()[k].max_frame == serial.extents()[k].max_frame);
    CHECK(first.extents()[k].min_deg == serial.extents()[k].min_deg);
    CHECK(first.extents()[k].max_deg == serial.extents()[k].max_deg);
  }
  CHECK(first.extents()[0].min_frame == 1);  // 10 at frames 1 and 2: the first
  CHECK(first.extents()[2].min_frame == 2);  // NaN at frame 1 is no extreme
}
