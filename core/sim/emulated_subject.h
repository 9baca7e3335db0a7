#pragma once
// The one emulated subject. The visualiser's built-in emulator, `record --device sim`,
// `measure --device sim`, `pivot --device sim` and `romscope sim` (its served exam and its
// --write-static calibration trial) all build the subject of a seed here, so the same seed is the
// same person in every door: the same joint, carriers and reach, the carriers strapped on the
// same way off the anatomy (misalign_deg, drawn from the seed), the same palpation errors. A
// calibration that `romscope sim --write-static` wrote for a seed therefore fits that seed's
// subject wherever it is served, and reads ~0° at rest.
#include <cstdint>
#include <optional>

#include "core/joints/catalogue.h"
#include "core/sim/exam_model.h"
#include "core/tracking/carrier.h"

namespace romscope {

// How far off the anatomy a subject's carriers are strapped unless a door is told otherwise
// (--misalign-deg): each carrier 0.5–1.5 × this about an axis drawn from the seed. A real limb's
// straps sit this far off; a calibration removes it.
inline constexpr double kEmulatedMisalignDeg = 25.0;

struct EmulatedSubject {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  std::uint32_t seed = 1;  // the subject, its carriers' mounting, its palpation errors
  double misalign_deg = kEmulatedMisalignDeg;
  double reach_fraction = 0.9;  // of the normal range, each direction
  double noise_rms3d_mm = 0.25;
  // the carriers it wears (unset: ExamConfig's default proximal and distal carriers)
  std::optional<CarrierDefinition> proximal, distal;
};

// The exam of that subject: every seed-drawn part of ExamConfig from the one seed.
inline ExamConfig emulatedExam(const EmulatedSubject& subject) {
  ExamConfig exam;
  exam.joint = subject.joint;
  exam.side = subject.side;
  if (subject.proximal) exam.proximal = *subject.proximal;
  if (subject.distal) exam.distal = *subject.distal;
  exam.seed = subject.seed;
  exam.misalign_deg = subject.misalign_deg;
  exam.misalign_seed = subject.seed;
  exam.landmark_seed = subject.seed;
  exam.reach_fraction = subject.reach_fraction;
  exam.noise_rms3d_mm = subject.noise_rms3d_mm;
  return exam;
}

// The subject of a seed with every other part as the doors' defaults.
inline ExamConfig emulatedExam(Joint joint, Side side, std::uint32_t seed) {
  EmulatedSubject subject;
  subject.joint = joint;
  subject.side = side;
  subject.seed = seed;
  return emulatedExam(subject);
}

}  // namespace romscope
