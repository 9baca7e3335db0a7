#pragma once
// The command line of romscope grade (app/grade.cpp).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace romscope::app {

CLI::App* addGradeCommand(CLI::App& cli, GradeOptions* options);

}  // namespace romscope::app
