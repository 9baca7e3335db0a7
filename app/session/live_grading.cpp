#include "app/session/live_grading.h"

#include "core/grading/exam_grading.h"

namespace romscope::app {
namespace {

bool hasPassive(const ExamRecord& exam, Side side, const std::string& direction) {
  for (const Measurement& m : exam.measurements)
    if (m.side == side && m.mode == ExamMode::Passive && m.direction == direction) return true;
  return false;
}

// What the grading waits for, as gradeRequestFromExam decides it: every graded direction of the
// injured side, and of the other side of a bilateral exam once it has any passive trial.
void missingPassive(const ExamRecord& exam, LiveGrading* g) {
  const std::vector<std::string> graded = gradedDirections(exam.joint);
  g->joint_not_graded = graded.empty();
  for (const Side side : {exam.side, otherSide(exam.side)}) {
    if (side != exam.side) {
      if (exam.protocol != Protocol::Bilateral) break;
      bool any = false;
      for (const std::string& d : graded) any = any || hasPassive(exam, side, d);
      if (!any) break;
    }
    for (const std::string& d : graded)
      if (!hasPassive(exam, side, d)) g->missing.push_back({side, d});
  }
}

}  // namespace

const LiveGrading& LiveGrader::update(Joint joint, Side injured, Protocol protocol,
                                      const std::vector<Measurement>& measurements,
                                      const std::vector<TrialTrace>& traces,
                                      const std::optional<CalibrationUsed>& injured_calibration,
                                      const std::optional<CalibrationUsed>& other_calibration) {
  if (count_ == measurements.size() && joint == joint_ && injured == side_ && protocol == protocol_)
    return grading_;
  count_ = measurements.size();
  joint_ = joint;
  side_ = injured;
  protocol_ = protocol;
  grading_ = {};
  ExamRecord exam;
  exam.joint = joint;
  exam.side = injured;
  exam.protocol = protocol;
  exam.measurements = measurements;
  exam.traces = traces;
  exam.calibration = injured_calibration.value_or(CalibrationUsed{});
  exam.other_side_calibration = other_calibration.value_or(CalibrationUsed{});
  try {
    grading_.result = gradeCn2016(gradeRequestFromExam(exam, Standard::Cn2016));
  } catch (const GradeError& e) {
    grading_.not_graded = e.what();
    missingPassive(exam, &grading_);
  }
  return grading_;
}

}  // namespace romscope::app
