// Tests core/measure/pipeline.cpp: the frame gate (residual, inter-marker distance), every
// InvalidReason, their invalid_reason column in the angle CSV, and readings between anatomical
// frames relative to a neutral (AnatomicalAlignment::anatomical_zero = false).
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "core/measure/angle_csv.h"
#include "core/measure/pipeline.h"

using namespace romscope;

namespace {

const CarrierDefinition kDistal{"distal", {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}}};
const CarrierDefinition kProximal{"proximal", {{0, 0, 0}, {0, 70, 0}, {-40, 20, 30}, {30, 40, 10}}};
// Markers 1, 2 and 4 on one line: with marker 3 hidden the fit is ill-conditioned.
const CarrierDefinition kLine{"line", {{0, 0, 0}, {50, 0, 0}, {0, 40, 0}, {100, 0, 0}}};

const Eigen::Matrix3d kMount =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
const Eigen::Vector3d kWhere(50, -80, -1500);

// Markers of a carrier whose carrier frame is C with marker 1 at o.
CarrierObservation observe(const CarrierDefinition& def, const Eigen::Matrix3d& C,
                           const Eigen::Vector3d& o = kWhere) {
  const Eigen::Matrix3d W = C * carrierFrame(def.markers_mm)->transpose();
  CarrierObservation obs;
  obs.count = static_cast<int>(def.markers_mm.size());
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
    obs.position_mm[i] = W * (def.markers_mm[i] - def.markers_mm[0]) + o;
    obs.visible[i] = true;
  }
  return obs;
}

Eigen::Matrix3d about(int axis, double deg) {
  return axisRotation(axis, deg * kRadPerDeg);
}

PipelineConfig gated(const CarrierDefinition& distal, bool two_carrier) {
  PipelineConfig cfg;
  cfg.sequence = *parseEulerSequence("ZXY");
  cfg.distal = distal;
  if (two_carrier) cfg.proximal = kProximal;
  cfg.gate = FrameGate{2.0, 3.0};
  return cfg;
}

// A pipeline with a neutral at the carriers' mounting pose.
MeasurementPipeline withNeutral(const PipelineConfig& cfg) {
  MeasurementPipeline p(cfg);
  p.beginNeutral();
  const CarrierObservation prox = observe(kProximal, kMount);
  REQUIRE(p.addNeutral(observe(cfg.distal, kMount), cfg.proximal ? &prox : nullptr));
  REQUIRE(p.finishNeutral());
  return p;
}

std::string csvRows(const std::vector<AngleFrame>& frames, bool two_carrier) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  {
    AngleCsvWriter w(f, nullptr, two_carrier);
    w.writeHeader();
    for (std::size_t i = 0; i < frames.size(); ++i)
      w.writeRow(static_cast<long>(i + 1), 0.5 * static_cast<double>(i), frames[i]);
    REQUIRE(w.flush());
  }
  std::rewind(f);
  std::string s;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  std::fclose(f);
  return s;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < s.size()) {
    const std::size_t nl = s.find('\n', at);
    out.push_back(s.substr(at, nl - at));
    at = nl == std::string::npos ? s.size() : nl + 1;
  }
  return out;
}

std::string lastCell(const std::string& line) {
  return line.substr(line.rfind(',') + 1);
}

}  // namespace

TEST_CASE("gate: one marker 5 mm off makes the frame invalid, reason residual") {
  MeasurementPipeline p = withNeutral(gated(kDistal, false));
  CarrierObservation obs = observe(kDistal, kMount * about(2, 20));
  const AngleFrame good = p.process(obs, nullptr);
  CHECK(good.valid);
  CHECK(good.reason == InvalidReason::None);
  obs.position_mm[3] += 5.0 * kMount.col(2);  // marker 4 pushed 5 mm off the carrier
  const AngleFrame bad = p.process(obs, nullptr);
  CHECK_FALSE(bad.valid);
  CHECK(bad.reason == InvalidReason::Residual);
  CHECK(bad.residual_distal_mm > 2.0);
  CHECK(bad.visible_distal == 4);
  // the same frame without a gate is read (the gate is what refuses it)
  PipelineConfig open = gated(kDistal, false);
  open.gate.reset();
  MeasurementPipeline q = withNeutral(open);
  const AngleFrame read = q.process(obs, nullptr);
  CHECK(read.valid);
  CHECK(read.reason == InvalidReason::None);
  // a looser gate passes it too
  PipelineConfig loose = gated(kDistal, false);
  loose.gate = FrameGate{bad.residual_distal_mm + 0.01, 100.0};
  CHECK(withNeutral(loose).process(obs, nullptr).valid);
}

TEST_CASE("gate: a stretched inter-marker distance under the residual gate, reason distance") {
  MeasurementPipeline p = withNeutral(gated(kDistal, false));
  CarrierObservation obs = observe(kDistal, kMount);
  // marker 2 slides 3.6 mm further along the 1→2 edge: that distance is 3.6 mm long, while the
  // fit spreads the error over four markers (RMS well under 2 mm)
  obs.position_mm[1] += 3.6 * kMount.col(0);
  const AngleFrame a = p.process(obs, nullptr);
  REQUIRE(a.residual_distal_mm < 2.0);  // the premise: the residual gate alone would pass it
  CHECK_FALSE(a.valid);
  CHECK(a.reason == InvalidReason::Distance);
  // a distance gate above the error passes the frame
  PipelineConfig loose = gated(kDistal, false);
  loose.gate->max_distance_error_mm = 3.7;
  CHECK(withNeutral(loose).process(obs, nullptr).valid);
  // a hidden marker's position is not used for the distances
  CarrierObservation hidden = obs;
  hidden.visible[1] = false;
  const AngleFrame h = p.process(hidden, nullptr);
  CHECK(h.valid);
  CHECK(h.reason == InvalidReason::None);
}

TEST_CASE("gate on the proximal carrier, two-carrier mode") {
  MeasurementPipeline p = withNeutral(gated(kDistal, true));
  const CarrierObservation d = observe(kDistal, kMount * about(2, 30));
  CarrierObservation prox = observe(kProximal, kMount);
  CHECK(p.process(d, &prox).reason == InvalidReason::None);
  prox.position_mm[2] += 8.0 * kMount.col(0);
  const AngleFrame a = p.process(d, &prox);
  CHECK_FALSE(a.valid);
  CHECK(a.reason == InvalidReason::Residual);
  CHECK(a.residual_proximal_mm > 2.0);
  CHECK(a.residual_distal_mm < 1e-9);
}

TEST_CASE("occluded: fewer than 3 markers on either carrier, or no proximal observation") {
  MeasurementPipeline p = withNeutral(gated(kDistal, true));
  CarrierObservation d = observe(kDistal, kMount);
  CarrierObservation prox = observe(kProximal, kMount);
  d.visible[0] = d.visible[2] = false;
  AngleFrame a = p.process(d, &prox);
  CHECK_FALSE(a.valid);
  CHECK(a.reason == InvalidReason::Occluded);
  CHECK(a.visible_distal == 2);
  d = observe(kDistal, kMount);
  d.position_mm[3] = Eigen::Vector3d::Constant(std::nan(""));  // a NaN marker is not visible
  CHECK(p.process(d, &prox).valid);                            // 3 left
  prox.visible[1] = prox.visible[3] = false;
  a = p.process(d, &prox);
  CHECK(a.reason == InvalidReason::Occluded);
  CHECK(a.visible_proximal == 2);
  CHECK(p.process(d, nullptr).reason == InvalidReason::Occluded);
}

TEST_CASE("ill-conditioned: three visible markers on a line") {
  MeasurementPipeline p = withNeutral(gated(kLine, false));
  CarrierObservation obs = observe(kLine, kMount);
  CHECK(p.process(obs, nullptr).valid);
  obs.visible[2] = false;
  const AngleFrame a = p.process(obs, nullptr);
  CHECK_FALSE(a.valid);
  CHECK(a.ill_conditioned);
  CHECK(a.reason == InvalidReason::IllConditioned);
}

TEST_CASE("no neutral: a reading relative to a neutral before one is captured") {
  MeasurementPipeline single(gated(kDistal, false));
  AngleFrame a = single.process(observe(kDistal, kMount), nullptr);
  CHECK_FALSE(a.valid);
  CHECK(a.reason == InvalidReason::NoNeutral);
  CHECK(a.visible_distal == 4);
  // two calibrated carriers read from the anatomical zero need none
  PipelineConfig cfg = gated(kDistal, true);
  cfg.anatomy = AnatomicalAlignment{};
  MeasurementPipeline zero(cfg);
  CHECK_FALSE(zero.needsNeutral());
  const CarrierObservation prox = observe(kProximal, kMount);
  CHECK(zero.process(observe(kDistal, kMount), &prox).valid);
  cfg.anatomy->anatomical_zero = false;  // … but relative to a neutral they do
  MeasurementPipeline rel(cfg);
  CHECK(rel.process(observe(kDistal, kMount), &prox).reason == InvalidReason::NoNeutral);
  // an occluded frame says occluded, not no-neutral
  CarrierObservation d = observe(kDistal, kMount);
  d.visible[0] = d.visible[1] = false;
  CHECK(single.process(d, nullptr).reason == InvalidReason::Occluded);
}

TEST_CASE("gimbal is flagged on a valid frame") {
  PipelineConfig cfg = gated(kDistal, false);
  cfg.sequence = *parseEulerSequence("ZXY");
  MeasurementPipeline p = withNeutral(cfg);
  const AngleFrame a = p.process(observe(kDistal, kMount * about(0, 90)), nullptr);
  CHECK(a.valid);
  CHECK(a.gimbal_lock);
  CHECK(a.reason == InvalidReason::Gimbal);
  const AngleFrame b = p.process(observe(kDistal, kMount * about(0, 70)), nullptr);
  CHECK(b.reason == InvalidReason::None);
}

TEST_CASE("the angle CSV's last column names the reason") {
  MeasurementPipeline p = withNeutral(gated(kDistal, true));
  const CarrierObservation prox = observe(kProximal, kMount);
  std::vector<AngleFrame> frames;
  frames.push_back(p.process(observe(kDistal, kMount * about(2, 10)), &prox));  // valid
  CarrierObservation d = observe(kDistal, kMount);
  d.position_mm[3] += 5.0 * kMount.col(2);
  frames.push_back(p.process(d, &prox));  // residual
  d = observe(kDistal, kMount);
  d.position_mm[1] += 3.6 * kMount.col(0);
  frames.push_back(p.process(d, &prox));  // distance
  d = observe(kDistal, kMount);
  d.visible[0] = d.visible[1] = false;
  frames.push_back(p.process(d, &prox));                                        // occluded
  frames.push_back(p.process(observe(kDistal, kMount * about(0, 90)), &prox));  // gimbal
  frames.push_back(MeasurementPipeline(gated(kDistal, true))
                       .process(observe(kDistal, kMount), &prox));  // no neutral
  AngleFrame ill;
  ill.visible_distal = 3;
  ill.ill_conditioned = true;
  ill.reason = InvalidReason::IllConditioned;
  frames.push_back(ill);
  const auto rows = lines(csvRows(frames, true));
  REQUIRE(rows.size() == 8);
  CHECK(lastCell(rows[0]) == "invalid_reason");
  CHECK(rows[1].back() == ',');  // valid: empty reason
  CHECK(rows[1].find(",1,") != std::string::npos);
  CHECK(lastCell(rows[2]) == "residual");
  CHECK(lastCell(rows[3]) == "distance");
  CHECK(lastCell(rows[4]) == "occluded");
  CHECK(lastCell(rows[5]) == "gimbal");
  CHECK(lastCell(rows[6]) == "no_neutral");
  CHECK(lastCell(rows[7]) == "ill_conditioned");
  // an invalid frame leaves its angles empty but keeps the residual it measured
  CHECK(rows[2].rfind("2,0.5,,,,0,", 0) == 0);
  // the column is last without a proximal carrier too
  const auto single = lines(csvRows({frames[1]}, false));
  CHECK(lastCell(single[0]) == "invalid_reason");
  CHECK(lastCell(single[1]) == "residual");
}

TEST_CASE("anatomical alignment, neutral-relative: the motion about the distal anatomical axes") {
  // carriers mounted arbitrarily; Ad, Ap = the anatomical axes in each carrier frame
  const Eigen::Matrix3d Ad = about(0, 35) * about(1, -50) * about(2, 20);
  const Eigen::Matrix3d Ap = about(2, 70) * about(0, 15);
  const Eigen::Matrix3d Cp0 = kMount, Cd0 = kMount * about(1, 40) * about(2, -25);
  // from the neutral, the distal bone turns 30° about its anatomical Z then 10° about its X
  // (Cd·Ad = Cd0·Ad·M), while the whole body turns by B
  const Eigen::Matrix3d M = about(2, 30) * about(0, 10);
  const Eigen::Matrix3d B = about(1, 60) * about(0, -20);
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    PipelineConfig cfg;
    cfg.preset = jointPreset(Joint::Knee, side);
    cfg.distal = kDistal;
    cfg.proximal = kProximal;
    cfg.anatomy = AnatomicalAlignment{Ad, Ap, false};
    MeasurementPipeline p(cfg);
    REQUIRE(p.needsNeutral());
    p.beginNeutral();
    const CarrierObservation prox0 = observe(kProximal, Cp0);
    REQUIRE(p.addNeutral(observe(kDistal, Cd0), &prox0));
    REQUIRE(p.finishNeutral());
    const CarrierObservation prox = observe(kProximal, B * Cp0, kWhere + Eigen::Vector3d(40, 0, 9));
    const AngleFrame a = p.process(observe(kDistal, B * Cd0 * Ad * M * Ad.transpose()), &prox);
    REQUIRE(a.valid);
    // Z-X-Y of M: 30, 10, 0 on the right; the left preset mirrors (β, γ → −β, −γ)
    const double s = side == Side::Right ? 1 : -1;
    CHECK(a.raw_deg[0] == doctest::Approx(30));
    CHECK(a.raw_deg[1] == doctest::Approx(s * 10));
    CHECK(std::abs(a.raw_deg[2]) < 1e-9);
    // = Adᵀ·(Cp0ᵀCd0)ᵀ(CpᵀCd)·Ad, and Ap plays no part
    const Eigen::Matrix3d rel = (Cp0.transpose() * Cd0).transpose() *
                                ((B * Cp0).transpose() * B * Cd0 * Ad * M * Ad.transpose());
    const EulerAngles e = decomposeEuler(presetRotation(*cfg.preset, Ad.transpose() * rel * Ad),
                                         cfg.preset->sequence);
    CHECK((a.raw_deg - e.deg()).norm() < 1e-9);
    // the anatomical zero reads the frames between the anatomical axes instead
    cfg.anatomy->anatomical_zero = true;
    MeasurementPipeline z(cfg);
    const AngleFrame b = z.process(observe(kDistal, B * Cd0 * Ad * M * Ad.transpose()), &prox);
    REQUIRE(b.valid);
    const EulerAngles ez =
        decomposeEuler(presetRotation(*cfg.preset, Ap.transpose() * Cp0.transpose() * Cd0 * Ad * M),
                       cfg.preset->sequence);
    CHECK((b.raw_deg - ez.deg()).norm() < 1e-9);
    CHECK((b.raw_deg - a.raw_deg).norm() > 1.0);
  }
}

TEST_CASE("anatomical alignment, single carrier: the motion about its anatomical axes") {
  const Eigen::Matrix3d Ad = about(1, 80) * about(0, -30);
  PipelineConfig cfg;
  cfg.sequence = *parseEulerSequence("ZXY");
  cfg.distal = kDistal;
  cfg.anatomy = AnatomicalAlignment{Ad, Eigen::Matrix3d::Identity(), true};
  MeasurementPipeline p(cfg);
  CHECK(p.needsNeutral());  // one carrier has no anatomical zero, whatever the flag says
  p.beginNeutral();
  REQUIRE(p.addNeutral(observe(kDistal, kMount)));
  REQUIRE(p.finishNeutral());
  const Eigen::Matrix3d M = about(2, -40) * about(0, 12) * about(1, 5);
  const AngleFrame a = p.process(observe(kDistal, kMount * Ad * M * Ad.transpose()), nullptr);
  REQUIRE(a.valid);
  CHECK((a.raw_deg - Eigen::Vector3d(-40, 12, 5)).norm() < 1e-9);
}
