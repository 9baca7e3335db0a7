#pragma once
// Grading one joint's ROM: CN-2016 C.7 joint-function loss with the contralateral joint
// subtracted (gradeCn2016), or % of normal against the catalogue's AAOS ranges (gradeAaos).
//
// Readings are the clinical ones `romscope grade --rom DIR=DEG` takes:
// - shoulder, wrist, hip, ankle: how far the motion went from neutral in that direction;
//   negative when it never reached neutral and stopped that far on the other side. A wrist moving
//   between 10° and 50° of flexion is flexion=50, extension=-10: C.7 note (2) then counts the
//   40° on the flexion side (30 %) and extension 100 %.
// - elbow and knee: flexion = the greatest flexion; extension = how far past full extension the
//   joint went: 5 = 5° of hyperextension, -10 = it stopped 10° short (the knee's table holds that
//   deficit as it is). The elbow's table zero of 90° is applied here: flexion 130 and extension
//   -20 (the least flexion 20°) are read at 40° and 70°.
// These are the readings every view shows (core/exam/direction.h, docs/readings.md).
// Readings are rounded half up to whole degrees before the band lookup (the standard states no
// rounding rule for ROM).
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error/error.h"
#include "core/joints/catalogue.h"

namespace romscope {

enum class Standard { Cn2016, Aaos };
std::optional<Standard> parseStandard(std::string_view text);  // "cn2016", "aaos"
std::string_view standardName(Standard standard);

// A request that cannot be graded (a direction the joint lacks, one missing, readings that
// contradict each other); the message names the direction.
class GradeError : public Error {
 public:
  explicit GradeError(const std::string& what) : Error(ErrorKind::Grade, what) {}
};

using DegreesByDirection = std::map<std::string, double>;  // slug → degrees

struct SideReadings {
  DegreesByDirection rom_deg;         // clinical readings (above)
  std::map<std::string, int> muscle;  // M0–M5 per direction; M5 where absent
  DegreesByDirection sd_deg;          // predicted SD; no borderline check where absent
  // direction → why its reading is uncertain (core/exam/plausibility.h: the carriers probably
  // misaligned with the anatomy); the grading marks it and adds the reason to its notes
  std::map<std::string, std::string> uncertain_reading;
};

struct GradeRequest {
  Standard standard = Standard::Cn2016;
  Joint joint = Joint::Elbow;
  SideReadings injured;
  std::optional<SideReadings> contralateral;  // C.7 note (3): its loss is subtracted
  // where the readings come from, for the output only: a stored exam and its sides
  std::int64_t exam_id = 0;
  std::optional<Side> injured_side, contralateral_side;
};

// The CN-2016 directions of a joint, in the contract's order; empty for neck and waist.
std::vector<std::string> gradedDirections(Joint joint);

// ±2 SD of a reading across a band edge: one degree there moves a direction by 10–20 points.
struct Borderline {
  double low_deg = 0, high_deg = 0;  // rom_deg ± 2 SD
  double edge_deg = 0;  // the crossed edge nearest rom_deg; half-up rounding puts 170|171 at 170.5
  double loss_below_pct = 0, loss_above_pct = 0;  // just below and just above that edge
  double loss_min_pct = 0, loss_max_pct = 0;      // over the whole interval
};

struct DirectionGrade {
  std::string direction;
  double reading_deg = 0;  // as given
  double rom_deg = 0;      // as the table is read: the elbow from 90°, note (2)'s one-side arc
  bool confined = false;   // note (2): never reached this side of the table's zero → 100 %
  int band = 0;            // 1 = best; 0 when confined
  std::string band_range;  // "31–40"; "note (2)" when confined
  int muscle = 5;
  double loss_pct = 0;
  std::optional<double> sd_deg;
  std::optional<Borderline> borderline;
  std::string uncertain;  // non-empty: the table value used is marked uncertain, and the choice
  std::string uncertain_reading;  // non-empty: the reading itself is uncertain, and why
};

struct SideGrade {
  std::vector<DirectionGrade> directions;
  double joint_loss_pct = 0;  // mean of the directions; knee: the sum, at most 100
};

// A CN-2016 chapter 5 clause that a single joint's loss reaches.
struct Clause {
  std::string id;  // "5.10.6-11"
  int grade = 10;  // 十级 = 10 … 一级 = 1
  double threshold_pct = 0;
  std::string text;     // paraphrased
  std::string text_zh;  // the same in Chinese
};

struct GradeResult {
  GradeRequest request;  // what was graded
  SideGrade injured;
  std::optional<SideGrade> contralateral;
  double net_loss_pct = 0;         // injured − contralateral, not below 0 (note 3)
  std::vector<Clause> clauses;     // reached by net_loss_pct, the most severe first
  std::vector<std::string> notes;  // choices (uncertain table values) this result depends on
};

// Throws GradeError for a joint C.7 does not grade, an unknown or missing direction, a muscle
// grade outside 0–5, a negative SD or readings that leave no motion.
GradeResult gradeCn2016(const GradeRequest& request);
// A note of GradeResult::notes in Chinese (the same text when it has no translation).
std::string_view noteInChinese(std::string_view note);
// The single-joint clauses (5.8.6-8, 5.9.6-9/-10, 5.10.6-11/-12) that loss_pct reaches.
std::vector<Clause> cn2016Clauses(Joint joint, double loss_pct);

// --standard aaos: % of the catalogue's normal range per direction.
struct AaosDirection {
  std::string direction;
  double reading_deg = 0;
  double rom_deg = 0;     // ROM in the direction from the neutral zero; elbow flexion from 0
  double normal_deg = 0;  // the catalogue's (0 for elbow and knee extension)
  std::optional<double> percent_of_normal;  // none where the normal is 0
  std::optional<double> deficit_deg;        // elbow and knee extension: short of full extension
  std::optional<double> contralateral_rom_deg;
  std::optional<double> percent_of_contralateral;
  std::string source;             // of the normal range
  std::string uncertain_reading;  // non-empty: the reading is uncertain, and why
};

struct AaosResult {
  GradeRequest request;
  std::vector<AaosDirection> directions;  // those given, in aaosDirections' order
  std::vector<std::string> notes;         // why readings are uncertain, each once
};

// The directions AAOS grades: every direction of the joint with a catalogue normal
// (core/exam/direction.h's jointDirections), in its order: the elbow's pronation and supination
// too, and the neck and waist. The ROM is the end position from the neutral zero (AAOS has no
// note (2)); the elbow's and knee's extension give the deficit instead.
std::vector<std::string> aaosDirections(Joint joint);
// Every direction is optional here; throws GradeError for one the joint lacks or not a number.
AaosResult gradeAaos(const GradeRequest& request);

}  // namespace romscope
