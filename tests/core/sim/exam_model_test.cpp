// Tests core/sim/exam_model.cpp end to end: simulated strays → labeling → pipeline → angles equal
// to the simulator's ground truth within the predicted noise, on both sides.
#include "core/sim/exam_model.h"

#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "core/io/carrier_json.h"
#include "core/measure/pipeline.h"
#include "core/tracking/labeling.h"

using namespace romscope;

namespace {

struct ExamOutcome {
  long valid = 0, frames = 0;
  double worst_sigma = 0;
  RomCapture rom;
  // per angle, over the valid frames: the truth's extremes and the largest predicted SD
  double truth_max[3] = {-1e9, -1e9, -1e9}, truth_min[3] = {1e9, 1e9, 1e9};
  double sd_max[3] = {0, 0, 0};
};

ExamOutcome runExam(Joint joint, Side side, double reach_fraction = 0.9) {
  ExamConfig cfg;
  cfg.joint = joint;
  cfg.side = side;
  cfg.reach_fraction = reach_fraction;
  cfg.seed = 77;
  ExamSimulator sim(cfg);
  PipelineConfig pc;
  pc.preset = jointPreset(joint, side);
  pc.proximal = cfg.proximal;
  pc.distal = cfg.distal;
  MeasurementPipeline pipeline(pc);
  StrayLabeler labeler({cfg.proximal, cfg.distal});
  SimFrame f;
  ExamOutcome out;
  const long neutral = 100;
  pipeline.beginNeutral();
  while (sim.next(&f)) {
    const std::span<const Eigen::Vector3d> strays(f.strays.data(),
                                                  static_cast<std::size_t>(f.stray_count));
    const auto labels = labeler.label(strays);
    const auto prox = labeler.observation(labels, 0, strays);
    const auto dist = labeler.observation(labels, 1, strays);
    if (f.frame <= neutral) {
      pipeline.addNeutral(dist, &prox);
      if (f.frame == neutral) REQUIRE(pipeline.finishNeutral());
      continue;
    }
    const AngleFrame a = pipeline.process(dist, &prox, f.frame, f.time_s);
    ++out.frames;
    if (!a.valid) continue;
    ++out.valid;
    for (int k = 0; k < 3; ++k) {
      out.truth_max[k] = std::max(out.truth_max[k], f.truth_clinical_deg[k]);
      out.truth_min[k] = std::min(out.truth_min[k], f.truth_clinical_deg[k]);
      if (std::isfinite(a.sd_deg[k])) out.sd_max[k] = std::max(out.sd_max[k], a.sd_deg[k]);
    }
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(a.sd_deg[k]))
        out.worst_sigma = std::max(
            out.worst_sigma, std::abs(a.clinical_deg[k] - f.truth_clinical_deg[k]) / a.sd_deg[k]);
  }
  out.rom = pipeline.rom();
  return out;
}

// The ROM's extremes against the truth's, with an absolute tolerance from the noise model: the
// extreme reading is the truth's extreme plus one frame's error, and every frame's error is under
// 5 predicted SD (worst_sigma < 5, checked beside); the exam model has no systematic bias (rigid
// carriers, the neutral taken from the same noisy subject), so no bias term is added.
void checkExtremes(const ExamOutcome& r, int k) {
  CAPTURE(k);
  CAPTURE(r.sd_max[k]);
  CHECK(std::abs(r.rom.extents()[k].max_deg - r.truth_max[k]) <= 5 * r.sd_max[k]);
  CHECK(std::abs(r.rom.extents()[k].min_deg - r.truth_min[k]) <= 5 * r.sd_max[k]);
}

// the subject's programmed extreme, sampled at the exam's frame rate: the peak falls between two
// frames at most, so the truth's sampled extreme is within 0.1° of the programmed one
void checkProgrammed(double truth_extreme, double programmed_deg) {
  CHECK(std::abs(truth_extreme - programmed_deg) <= 0.1);
}

}  // namespace

TEST_CASE(
    "simulated elbow exam: every frame valid, angles within the predicted noise of the truth") {
  for (Side side : {Side::Right, Side::Left}) {
    const ExamOutcome r = runExam(Joint::Elbow, side);
    CHECK(r.valid == r.frames);  // the occluded marker leaves 3 of 4
    CHECK(r.worst_sigma < 5.0);
    // 90 % of the normal ranges: flexion 135°, pronation and supination 72°
    checkProgrammed(r.truth_max[0], 135);
    checkProgrammed(r.truth_max[2], 72);
    checkProgrammed(r.truth_min[2], -72);
    for (int k : {0, 2}) checkExtremes(r, k);
  }
}

TEST_CASE("an injured subject reaches its fraction of the normal range") {
  // a stiff elbow at half the normal range: flexion 75°, pronation and supination 40°
  const ExamOutcome r = runExam(Joint::Elbow, Side::Left, 0.5);
  CHECK(r.valid == r.frames);
  checkProgrammed(r.truth_max[0], 75);
  checkProgrammed(r.truth_max[2], 40);
  checkProgrammed(r.truth_min[2], -40);
  for (int k : {0, 2}) checkExtremes(r, k);
}

TEST_CASE("simulated exams of the lower limb follow the same chain") {
  for (Joint j : {Joint::Knee, Joint::Hip, Joint::Ankle}) {
    const ExamOutcome r = runExam(j, Side::Left);
    INFO(jointName(j));
    CHECK(r.valid >= r.frames - 2);
    CHECK(r.worst_sigma < 5.0);
    CHECK(r.rom.extents()[0].range_deg() > 30);
  }
}

TEST_CASE("the committed default carriers are the simulator's and pass the definition check") {
  const auto defs = loadCarriersJson(std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json");
  REQUIRE(defs.size() == 2);
  const CarrierDefinition expected[2] = {ExamConfig::defaultProximalCarrier(),
                                         ExamConfig::defaultDistalCarrier()};
  for (int k = 0; k < 2; ++k) {
    CHECK(defs[k].name == expected[k].name);
    REQUIRE(defs[k].markers_mm.size() == expected[k].markers_mm.size());
    for (std::size_t i = 0; i < defs[k].markers_mm.size(); ++i)
      CHECK((defs[k].markers_mm[i] - expected[k].markers_mm[i]).norm() < 1e-12);
    CHECK(checkCarrierDefinition(defs[k]).empty());
  }
}

TEST_CASE("the simulator is repeatable for a seed") {
  ExamConfig cfg;
  ExamSimulator a(cfg), b(cfg);
  SimFrame fa, fb;
  for (int k = 0; k < 200; ++k) {
    REQUIRE(a.next(&fa));
    REQUIRE(b.next(&fb));
    REQUIRE(fa.stray_count == fb.stray_count);
    for (int i = 0; i < fa.stray_count; ++i) CHECK(fa.strays[i] == fb.strays[i]);
  }
}
