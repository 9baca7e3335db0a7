#pragma once
// romscope grade's terminal view: a table per side (direction, reading, the ROM the table is
// read at, band, muscle grade, loss %, borderline), the joint, contralateral and net loss, the
// clauses reached and the choices the result rests on; or the % of normal table for aaos.
#include <string>

#include "core/grading/grade.h"

namespace romscope::app {

std::string gradeText(const GradeResult& result);
std::string aaosText(const AaosResult& result);

}  // namespace romscope::app
