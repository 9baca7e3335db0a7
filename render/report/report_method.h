#pragma once
// The report's "Method" lines from what the exam kept: the carriers, the calibration and each
// carrier's misalignment from the anatomy, the angle sequence, the neutral, the grading method.
#include <string>
#include <vector>

#include "core/exam/exam_record.h"

namespace romscope::report {

std::vector<std::string> methodLines(const ExamRecord& exam, bool chinese);

}  // namespace romscope::report
