// romscope: real-time joint range-of-motion measurement from an NDI Polaris.
// main() only parses the command line and runs the one subcommand it names through the guard;
// each command family declares its own options and runner (cli_command.h, cli_*.cpp).
#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/command_guard.h"
#include "core/error/error.h"

namespace {

using namespace romscope::app;

int run(int argc, char** argv) {
  CLI::App cli{
      "romscope: joint range of motion from an NDI Polaris optical tracker.\n"
      "With no subcommand: the visualiser (a window; without a display, the terminal "
      "live view)"};
  cli.require_subcommand(0, 1);
  CommandTable table;
  addVisualiserOptions(cli, table);
  addAnalysisCommands(cli, table);
  addMeasureCommand(cli, table);
  addStoreCommands(cli, table);
  addDeviceCommands(cli, table);
  addCalibrationCommands(cli, table);
  addFileCommands(cli, table);
  addSimCommand(cli, table);
  addBenchCommand(cli, table);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // CLI11 prints its own message; a usage error's code
    const int code = cli.exit(e);
    return code == 0 ? 0 : romscope::exitCode(romscope::ErrorKind::Usage);
  }
  const Command& command = table.chosen();
  return runGuarded(command.name.c_str(), command.run);
}

}  // namespace

int main(int argc, char** argv) {
  return runGuarded("", [&] { return run(argc, argv); });
}
