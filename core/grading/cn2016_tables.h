#pragma once
// CN-2016 《人体损伤致残程度分级》 Appendix C.7 (docs/clinical-rom.md §1): per joint and direction the
// ROM bands in integer degrees, best first, and each band's loss % per muscle grade (≤M1, M2, M3,
// M4, M5). The values come from a transcription of the standard not checked against
// the official PDF (docs/clinical-rom.md §1.4); an uncertain band carries the choice made.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/joints/catalogue.h"

namespace romscope::cn2016 {

// Readings ≥ lower_deg (and below the band before) lose loss_pct[column], column 0 = ≤M1 …
// 4 = M5. The last band of a table has no lower bound.
struct Band {
  int lower_deg = 0;
  std::array<int, 5> loss_pct{};
  std::string_view uncertain;  // non-empty: why this band's values are uncertain
};

// Where a table's zero is, and so how readings become the ROM it is read at (grade.h).
enum class TableFrame {
  Neutral,      // ROM from the neutral-zero position; note (2) for motion confined to one side
  ElbowNinety,  // C.7.2 note: 90° of flexion is the table's 0°; note (2) about that zero
  KneeDeficit,  // C.7.5 note: extension ≤ 0 is the deficit, flexion the greatest flexion
};

struct DirectionTable {
  std::string_view direction;  // slug: "flexion", "internal_rotation"
  std::string_view opposite;   // the other direction on the same axis
  std::string_view name_zh;    // 前屈
  std::vector<Band> bands;     // best first
};

struct JointTable {
  Joint joint = Joint::Shoulder;
  TableFrame frame = TableFrame::Neutral;
  bool sum_capped = false;  // knee: flexion loss + extension loss, at most 100 %; else the mean
  std::vector<DirectionTable> directions;  // the contract's order
};

// The choices made where the transcription is uncertain, as the results flag them.
inline constexpr std::string_view kHipExtensionChoice =
    "hip extension 6-10° and 1-5°: the transcription's rows (M5 20 % and 50 %) are used; CALC "
    "has 40 % and 60 %; not checked against the official PDF (docs/clinical-rom.md §1.4)";
inline constexpr std::string_view kElbowNote2 =
    "elbow: note (2) is applied about the table's 90° zero (motion that never crosses 90° counts "
    "the other direction 100 %); the standard's own example is the wrist";

// nullptr for the joints C.7 does not grade (neck, waist: CN-2016 clause 6.3 "四肢大关节").
const JointTable* jointTable(Joint joint);
const DirectionTable* directionTable(const JointTable& joint, std::string_view direction);

// The band (0 = best) an integer reading falls in.
int bandIndex(const DirectionTable& table, int reading_deg);
// "151–170", "≥171", "≤30" (band 0 = best).
std::string bandRange(const DirectionTable& table, int band);
// Muscle grade 0–5 → the matrix column (M0 and M1 share "≤M1").
int muscleColumn(int muscle);

}  // namespace romscope::cn2016
