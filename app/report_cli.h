#pragma once
// The command lines of romscope report and romscope verify (app/report.cpp).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace romscope::app {

CLI::App* addReportCommand(CLI::App& cli, ReportOptions* options);
CLI::App* addVerifyCommand(CLI::App& cli, VerifyOptions* options);

}  // namespace romscope::app
