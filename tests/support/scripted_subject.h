#pragma once
// The emulator's scripted elbow subject the visualiser's exam-session tests feed through
// ScriptedExam: still for 2 s (the neutral window), then flexion to 90 % of the normal 150° and
// back, then pronation/supination to 90 % of 80°; seed 7 draws its noise, phantoms and occlusion.
// One definition, so those tests agree on what the subject does.
#include "core/sim/exam_model.h"

namespace romscope::test {

inline ExamConfig scriptedElbowExam() {
  ExamConfig c;
  c.joint = Joint::Elbow;
  c.side = Side::Right;
  c.seed = 7;
  return c;
}

}  // namespace romscope::test
