#pragma once
// The Subject panel's grading: the session's trials graded as the exam would be saved (CN-2016
// C.7 on the passive trials, the other side of a bilateral exam as the contralateral), so the
// assessor sees the joint-function loss while examining. Recomputed only when the trials change.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/exam/exam_record.h"
#include "core/grading/grade.h"

namespace romscope::app {

// A direction still without a passive trial, so the grading waits for it.
struct MissingPassive {
  Side side = Side::Right;
  std::string direction;  // slug
};

struct LiveGrading {
  std::optional<GradeResult> result;
  std::string not_graded;  // why not, while trials are missing (GradeError's text, English)
  // the same, for the panel to say in either language: the joint is not graded (neck, waist),
  // or these directions lack a passive trial (the injured side's, then the other side's)
  bool joint_not_graded = false;
  std::vector<MissingPassive> missing;
};

class LiveGrader {
 public:
  // traces and each side's calibration (nullopt: none yet) let the grading mark the readings of
  // uncalibrated trials whose undriven angles swung (core/exam/plausibility.h) uncertain.
  const LiveGrading& update(Joint joint, Side injured, Protocol protocol,
                            const std::vector<Measurement>& measurements,
                            const std::vector<TrialTrace>& traces = {},
                            const std::optional<CalibrationUsed>& injured_calibration = {},
                            const std::optional<CalibrationUsed>& other_calibration = {});

 private:
  LiveGrading grading_;
  std::optional<std::size_t> count_;
  Joint joint_ = Joint::Elbow;
  Side side_ = Side::Right;
  Protocol protocol_ = Protocol::Unilateral;
};

}  // namespace romscope::app
