#pragma once
// From a side's clinical readings (grade.h) to the ROM each direction's table is read at: the
// neutral-zero arc on one side of neutral (C.7 note 2), the elbow from its 90° zero, the knee's
// greatest flexion and extension deficit. Shared by the CN-2016 and the AAOS grading.
#include "core/grading/cn2016_tables.h"
#include "core/grading/grade.h"

namespace romscope::grading {

struct TableRom {
  double rom_deg = 0;
  bool note2 = false;  // a rounded rom_deg below 0 is motion confined to the other side: 100 %
};

// A missing reading of the opposite direction counts as reaching the table's zero (neutral; the
// elbow: full extension, or flexion past 90°). Throws GradeError when the readings of the axis
// leave no motion (the least reached beyond the greatest).
TableRom tableRom(const cn2016::JointTable& joint, const cn2016::DirectionTable& direction,
                  const DegreesByDirection& readings);

// Half up to whole degrees (170.5 → 171).
int roundedDeg(double deg);

}  // namespace romscope::grading
