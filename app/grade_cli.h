#pragma once
// The command line of romscope grade (app/grade.cpp).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace romscope::app {

CLI::App* addGradeCommand(CLI::App& cli, GradeOptions* options);

// The degrees of one DIRECTION=DEG item of --rom, --contralateral (a reading: a finite number
// from -180 to 180°, for no joint angle goes past half a turn either way) or --sd (a predicted
// SD: from 0 to 90°). Throws UsageError naming the option, the item and the allowed range.
inline constexpr double kGradeReadingLimitDeg = 180;
inline constexpr double kGradeSdLimitDeg = 90;
double gradeDegrees(const std::string& option, const std::string& direction,
                    const std::string& value, bool is_sd);

}  // namespace romscope::app
