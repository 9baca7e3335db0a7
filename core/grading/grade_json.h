#pragma once
// Grading results as JSON (romscope grade --json, docs/cli.md §2.5):
// cn2016: {"standard": "cn2016", "joint", ["exam", "side",] "directions": [{"direction",
//   "reading_deg", "rom_deg", "band", "band_range", "muscle", "loss_pct", "confined", "sd_deg",
//   "borderline"[, "borderline_edge_deg", "borderline_loss_pct": [below, above],
//   "borderline_interval_deg": [low, high], "borderline_loss_range_pct": [min, max]],
//   "uncertain"}], "joint_loss_pct", "contralateral": null | {["side",] "directions",
//   "joint_loss_pct"}, "contralateral_loss_pct" (null without one), "net_loss_pct",
//   "clauses": [{"clause", "grade", "threshold_pct", "text"}], "notes": [...]}
// "band" is null where note (2) applies; "sd_deg" and "uncertain" are null where there is none.
// aaos: {"standard": "aaos", "joint", ["exam", "side", "contralateral_side",] "directions":
//   [{"direction", "reading_deg", "rom_deg", "normal_deg", "percent_of_normal", "deficit_deg",
//   "contralateral_rom_deg", "percent_of_contralateral", "source"}]} (null where not defined).
#include <string>

#include "core/grading/grade.h"

namespace romscope {

// indent < 0: one line.
std::string gradeToJson(const GradeResult& result, int indent = 2);
std::string aaosToJson(const AaosResult& result, int indent = 2);

}  // namespace romscope
