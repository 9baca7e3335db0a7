#include "app/grade_cli.h"

#include <cstdlib>

#include "app/angle_choice.h"
#include "app/number_checks.h"

namespace romscope::app {

CLI::App* addGradeCommand(CLI::App& cli, GradeOptions* o) {
  auto* grade = cli.add_subcommand(
      "grade", "CN-2016 C.7 joint-function loss (or % of normal) from readings or a stored exam");
  grade->add_option("--standard", o->standard, "cn2016 (default) or aaos (% of normal)");
  auto* joint =
      grade->add_option("--joint", o->joint, "shoulder, elbow, wrist, hip, knee or ankle");
  auto* rom = grade->add_option(
      "--rom", o->rom,
      "Passive ROM per direction, e.g. flexion=50,extension=-10 (negative: stopped short of "
      "neutral; elbow extension = the least flexion; knee extension ≤ 0 = the deficit)");
  auto* muscle = grade->add_option("--muscle", o->muscle,
                                   "Muscle grade per direction, e.g. flexion=M4 "
                                   "(default M5)");
  auto* contralateral = grade->add_option("--contralateral", o->contralateral,
                                          "The other side's ROM per direction (C.7 note 3)");
  auto* sd = grade->add_option("--sd", o->sd,
                               "Predicted SD per direction, e.g. flexion=1.5: ±2 SD across a "
                               "band edge is flagged borderline");
  auto* exam = grade->add_option("--exam", o->exam_id,
                                 "Grade a stored exam: its side and the other one, passive trials");
  grade->add_option("--db", o->db,
                    "Store for --exam (default: $ROMSCOPE_DB, else "
                    "$XDG_DATA_HOME/romscope/romscope.db)");
  grade->add_flag("--json", o->json, "JSON instead of a table");
  for (auto* option : {joint, rom, muscle, contralateral, sd}) exam->excludes(option);
  return grade;
}

double gradeDegrees(const std::string& option, const std::string& direction,
                    const std::string& value, bool is_sd) {
  const NumberRange range = is_sd ? NumberRange{0, kGradeSdLimitDeg, "°"}
                                  : NumberRange{-kGradeReadingLimitDeg, kGradeReadingLimitDeg, "°"};
  const std::string problem = numberProblem(value, range);
  if (!problem.empty())
    throw UsageError(option + ": " + direction + "=" + value + ": " + problem +
                     (is_sd ? "" : "; a joint angle goes at most half a turn either way"));
  return std::strtod(value.c_str(), nullptr);
}

}  // namespace romscope::app
