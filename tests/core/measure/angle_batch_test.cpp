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

#include "core/error/error.h"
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

struct Split {
  unsigned threads;
  std::size_t block;
};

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

// The reference the batch must match: every frame through process() in order, its CSV rows and
// its valid and flagged counts. Without a proximal's columns, the distal carrier alone.
struct FrameByFrame {
  std::string rows;
  AngleBatchTotals totals;
};

FrameByFrame frameByFrame(MeasurementPipeline& p, const TrcData& t,
                          const std::vector<std::size_t>& dc, const std::vector<std::size_t>* pc) {
  FrameByFrame want;
  for (std::size_t f = 0; f < t.frameCount(); ++f) {
    const CarrierObservation d = observeCarrier(t, f, dc);
    const CarrierObservation q = pc ? observeCarrier(t, f, *pc) : CarrierObservation{};
    const AngleFrame a = p.process(d, pc ? &q : nullptr, t.frame_numbers[f], t.times_s[f]);
    want.totals.valid += a.valid ? 1 : 0;
    ++want.totals.reasons[static_cast<std::size_t>(a.reason)];
    appendAngleCsvRow(want.rows, nullptr, pc != nullptr, t.frame_numbers[f], t.times_s[f], a);
  }
  return want;
}

std::size_t flagged(const AngleBatchTotals& totals, InvalidReason r) {
  return totals.reasons[static_cast<std::size_t>(r)];
}

// What the batch gave against the frame-by-frame reference: the rows byte for byte, the counts,
// and the ROM with the first frame (and its time) that reached each extreme.
void checkSameAsFrameByFrame(const std::string& rows, const AngleBatchTotals& totals,
                             const MeasurementPipeline& batch, const FrameByFrame& want,
                             const MeasurementPipeline& serial) {
  CHECK(rows == want.rows);
  CHECK(totals.valid == want.totals.valid);
  CHECK(totals.reasons == want.totals.reasons);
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

}  // namespace

TEST_CASE("angles in blocks on several threads are the angles frame by frame") {
  const TrcData t = trial();
  const std::vector<std::size_t> pc{0, 1, 2, 3}, dc{4, 5, 6, 7};
  MeasurementPipeline serial = pipelineWithNeutral(t, dc, pc);
  const FrameByFrame want = frameByFrame(serial, t, dc, &pc);
  REQUIRE(want.totals.valid > 2000);
  REQUIRE(flagged(want.totals, InvalidReason::Occluded) +
              flagged(want.totals, InvalidReason::Residual) +
              flagged(want.totals, InvalidReason::Distance) >
          10);

  for (const Split split : {Split{1, 100000}, Split{2, 7}, Split{3, 500}, Split{4, 1000}}) {
    CAPTURE(split.threads);
    CAPTURE(split.block);
    MeasurementPipeline batch = pipelineWithNeutral(t, dc, pc);
    std::string got;
    const AngleBatchTotals totals =
        processTrialAngles(batch, t, {&dc, &pc}, [&](std::string_view rows) { got += rows; },
                           {split.threads, split.block});
    checkSameAsFrameByFrame(got, totals, batch, want, serial);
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

namespace {

// Skin clusters (±1.5 mm per axis, so each gate comes from its own spread above the 2 mm floor)
// with every way the two carriers' verdicts can meet: a thigh marker displaced while the shank
// is fine (the proximal gate decides), the shank occluded while the thigh is displaced (the
// distal's occlusion decides), the shank displaced while the thigh is occluded (the distal gate
// decides over the proximal's occlusion), both displaced.
TrcData skinTrial() {
  TrcData t;
  for (int i = 1; i <= 4; ++i) t.labels.push_back("thigh_" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) t.labels.push_back("shank_" + std::to_string(i));
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> skin(-1.5, 1.5);
  for (int f = 0; f < 2400; ++f) {
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(f / 100.0);
    const Eigen::Matrix3d thigh =
        about({0, 1, 0.2}, 25 * std::sin(f * 0.06)) * about({1, -2, 0.5}, 40);
    const Eigen::Matrix3d shank = thigh * about({0, 0, 1}, 30 + 30 * std::sin(f * 0.06 + 1));
    const Eigen::Vector3d hip(2 * f - 400.0, 100, -1600);
    const Eigen::Vector3d knee = hip + thigh * Eigen::Vector3d(0, -400, 0);
    for (int m = 0; m < 8; ++m) {
      Eigen::Vector3d p = m < 4 ? Eigen::Vector3d(thigh * kThigh[m] + hip)
                                : Eigen::Vector3d(shank * kShank[m - 4] + knee);
      p += Eigen::Vector3d(skin(rng), skin(rng), skin(rng));
      if (m == 1 && f % 53 == 0) p += Eigen::Vector3d(0, 25, 0);            // thigh displaced
      if (m == 5 && f % 71 == 0) p += Eigen::Vector3d(18, -9, 4);           // shank displaced
      if ((m == 4 || m == 6) && f % 106 == 0) p.setConstant(std::nan(""));  // shank occluded
      if ((m == 0 || m == 2) && f % 142 == 0) p.setConstant(std::nan(""));  // thigh occluded
      for (int k = 0; k < 3; ++k) t.coords_mm.push_back(p[k]);
    }
  }
  return t;
}

struct SpreadCase {
  const char* name;
  bool two;
  std::array<bool, 2> from_spread;  // otherwise the rigid 2 mm gate, set from the start
};

// The pipeline as a separate gate pass sets it up: each cluster's gate from carrierSpread over
// every frame (rigid mean layouts from the first 100 frames), or open where the batch measures it.
MeasurementPipeline skinPipeline(const TrcData& t, const SpreadCase& c, bool open,
                                 std::array<CarrierGate, 2>& gates) {
  const std::vector<std::size_t> cols[2] = {{4, 5, 6, 7}, {0, 1, 2, 3}};
  PipelineConfig config;
  config.sequence = *parseEulerSequence("ZXY");
  CarrierDefinition defs[2];
  for (std::size_t k = 0; k < 2; ++k) {
    defs[k] =
        rigidMeanLayout(k ? "thigh" : "shank", observeCarrier(t, 0, 100, cols[k]), "t.trc").layout;
    gates[k] =
        c.from_spread[k] ? clusterGate(carrierSpread(defs[k], t, cols[k])) : rigidCarrierGate();
  }
  const auto gate = [&](std::size_t k) {
    return open && c.from_spread[k] ? kOpenGate : gates[k].gate;
  };
  config.distal = defs[0];
  config.gate = gate(0);
  if (c.two) {
    config.proximal = defs[1];
    config.proximal_gate = gate(1);
  }
  MeasurementPipeline p(config);
  p.beginNeutral();
  for (std::size_t f = 0; f < 100; ++f) {
    const auto d = observeCarrier(t, f, cols[0]), q = observeCarrier(t, f, cols[1]);
    p.addNeutral(d, c.two ? &q : nullptr);
  }
  REQUIRE(p.finishNeutral());
  return p;
}

}  // namespace

TEST_CASE("gates measured from the spread after the analysis give the rows of gating first") {
  const TrcData t = skinTrial();
  const std::vector<std::size_t> dc{4, 5, 6, 7}, pc{0, 1, 2, 3};
  for (const SpreadCase c : {SpreadCase{"two clusters", true, {true, true}},
                             SpreadCase{"a rigid distal, a cluster proximal", true, {false, true}},
                             SpreadCase{"a cluster distal, a rigid proximal", true, {true, false}},
                             SpreadCase{"one cluster", false, {true, false}}}) {
    CAPTURE(c.name);
    std::array<CarrierGate, 2> gates;
    MeasurementPipeline serial = skinPipeline(t, c, false, gates);
    for (std::size_t k = 0; k < 2; ++k)
      if (c.from_spread[k]) REQUIRE(gates[k].gate.max_residual_mm > kClusterGateFloorMm);
    const FrameByFrame want = frameByFrame(serial, t, dc, c.two ? &pc : nullptr);
    REQUIRE(flagged(want.totals, InvalidReason::Residual) > 20);
    REQUIRE(flagged(want.totals, InvalidReason::Occluded) > 10);
    for (const Split split : {Split{1, 100000}, Split{2, 7}, Split{3, 500}}) {
      CAPTURE(split.threads);
      MeasurementPipeline batch = skinPipeline(t, c, true, gates);
      std::string got;
      AngleBatchOptions options{split.threads, split.block, c.from_spread};
      const AngleBatchTotals totals = processTrialAngles(
          batch, t, {&dc, c.two ? &pc : nullptr}, [&](std::string_view rows) { got += rows; },
          options);
      checkSameAsFrameByFrame(got, totals, batch, want, serial);
      for (std::size_t k = 0; k < 2; ++k) {
        REQUIRE(totals.spread_gates[k].has_value() == c.from_spread[k]);
        if (!c.from_spread[k]) continue;
        CHECK(totals.spread_gates[k]->gate.max_residual_mm == gates[k].gate.max_residual_mm);
        CHECK(totals.spread_gates[k]->gate.max_distance_error_mm ==
              gates[k].gate.max_distance_error_mm);
        CHECK(totals.spread_gates[k]->why == gates[k].why);
      }
    }
  }
}

TEST_CASE("a gate from the spread needs the carrier's gate open and the closed-form solver") {
  const TrcData t = skinTrial();
  const std::vector<std::size_t> dc{4, 5, 6, 7}, pc{0, 1, 2, 3};
  std::array<CarrierGate, 2> gates;
  const SpreadCase c{"two clusters", true, {true, true}};
  MeasurementPipeline closed = skinPipeline(t, c, false, gates);  // gates already set
  const auto run = [&](MeasurementPipeline& p) {
    processTrialAngles(p, t, {&dc, &pc}, [](std::string_view) {}, {0, 8192, {true, true}});
  };
  CHECK_THROWS_WITH_AS(run(closed), doctest::Contains("open"), Error);
}

TEST_CASE(
    "a frame over a measured gate keeps only what an invalid frame has, in process()'s order") {
  AngleFrame open;
  open.valid = true;
  open.raw_deg = open.clinical_deg = Eigen::Vector3d(10, 20, 30);
  open.sd_deg = open.raw_sd_deg = Eigen::Vector3d(0.1, 0.2, 0.3);
  open.gimbal_margin_deg = 40;
  open.residual_distal_mm = 1.0;
  open.residual_proximal_mm = 3.0;
  open.visible_distal = 4;
  open.visible_proximal = 3;
  FrameGateInputs in;
  in[0] = {2.5, InvalidReason::None, true};  // distal: distance error 2.5 mm
  in[1] = {1.0, InvalidReason::None, true};
  const FrameGate g{2.0, 4.0};
  SUBCASE("under every gate: unchanged") {
    const AngleFrame a =
        gateAfterSpread(open, in, {FrameGate{2.0, 4.0}, FrameGate{4.0, 8.0}}, true);
    CHECK(a.valid);
    CHECK(a.reason == InvalidReason::None);
    CHECK(a.clinical_deg == open.clinical_deg);
  }
  SUBCASE("the proximal's residual") {
    const AngleFrame a = gateAfterSpread(open, in, {g, g}, true);
    CHECK_FALSE(a.valid);
    CHECK(a.reason == InvalidReason::Residual);
    CHECK(a.clinical_deg == Eigen::Vector3d::Zero());
    CHECK(a.raw_sd_deg == Eigen::Vector3d::Zero());
    CHECK(a.gimbal_margin_deg == 0);
    CHECK(a.residual_proximal_mm == 3.0);
    CHECK(a.visible_distal == 4);
    CHECK(a.visible_proximal == 3);
  }
  SUBCASE("the distal's distance error, before the proximal's residual") {
    const AngleFrame a = gateAfterSpread(open, in, {FrameGate{2.0, 2.0}, g}, true);
    CHECK(a.reason == InvalidReason::Distance);
  }
  SUBCASE("a single carrier's proximal inputs are not looked at") {
    const AngleFrame a = gateAfterSpread(open, in, {g, g}, false);
    CHECK(a.valid);
  }
  SUBCASE("the distal's own verdict (occluded) decides before the proximal's measured gate") {
    AngleFrame occluded;
    occluded.visible_distal = 2;
    occluded.reason = InvalidReason::Occluded;
    in[0] = {0, InvalidReason::Occluded, false};
    const AngleFrame a = gateAfterSpread(occluded, in, {g, g}, true);
    CHECK(a.reason == InvalidReason::Occluded);
  }
  SUBCASE("the distal's measured gate decides over the proximal's occlusion") {
    AngleFrame prox_occluded = open;
    prox_occluded.valid = false;
    prox_occluded.reason = InvalidReason::Occluded;
    in[1] = {0, InvalidReason::Occluded, false};
    const AngleFrame a = gateAfterSpread(prox_occluded, in, {FrameGate{0.5, 4.0}, g}, true);
    CHECK(a.reason == InvalidReason::Residual);
  }
}
