#include "app/gui/live_grading.h"

#include "core/grading/exam_grading.h"

namespace romscope::app {

const LiveGrading& LiveGrader::update(Joint joint, Side injured, Protocol protocol,
                                      const std::vector<Measurement>& measurements) {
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
  try {
    grading_.result = gradeCn2016(gradeRequestFromExam(exam, Standard::Cn2016));
  } catch (const GradeError& e) {
    grading_.not_graded = e.what();
  }
  return grading_;
}

}  // namespace romscope::app
