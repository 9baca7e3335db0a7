#pragma once
// A stored exam as a grade request: its passive trials (C.7 note 4), the exam's side as the
// injured one and, in a bilateral exam, the other side as the contralateral (note 3); per
// direction the trial that reached furthest (its reading, core/exam/direction.h, as stored), with
// its muscle grade and predicted SD.
#include "core/exam/exam_record.h"
#include "core/grading/grade.h"

namespace romscope {

// Throws GradeError naming the side and the directions without a passive trial: every direction
// for cn2016 (the other side of a bilateral exam too, once it has any), at least one for aaos.
// An exam with no passive trial on the other side is graded without the contralateral.
GradeRequest gradeRequestFromExam(const ExamRecord& exam, Standard standard);

}  // namespace romscope
