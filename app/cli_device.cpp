// pivot and record: their options and runners (cli_command.h).
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"

namespace romscope::app {

void addDeviceCommands(CLI::App& cli, CommandTable& table) {
  const auto pv_ptr = std::make_shared<PivotOptions>();
  PivotOptions& pv = *pv_ptr;
  auto* pivot = cli.add_subcommand(
      "pivot", "Pivot calibration of a pointer: its tip in a divot while it is rotated");
  addDeviceOption(pivot, &pv.device);
  pivot->add_option("--pointer", pv.pointer_path, "Pointer definition (JSON, markers_mm)")
      ->required();
  pivot->add_option("--seconds", pv.seconds, "How long to collect (default 15)")
      ->check(finiteIn(0.5, 3600, "s"));
  pivot->add_option("--output", pv.output, "Pointer JSON to write, with tip_mm")->required();
  pivot->add_option("--tool", pv.tool, ".rom file: the Polaris tracks the pointer as a tool");
  addReplaySpeedOption(pivot, &pv.replay_speed,
                       "Recordings: 0 = as fast as possible (default), 1 = real time");
  addSeedOption(pivot, &pv.seed);
  table.add(pivot, "pivot", [pv_ptr] { return runPivot(*pv_ptr); });

  const auto re_ptr = std::make_shared<RecordOptions>();
  RecordOptions& re = *re_ptr;
  auto* record = cli.add_subcommand("record", "Record raw tracker frames");
  addDeviceOption(record, &re.device, "Serial path, tcp://HOST:PORT or sim");
  record->add_option("--seconds", re.seconds, "How long to record (default 10)")
      ->check(finiteIn(0.1, 86400, "s"));
  record->add_option("--tools", re.tools, "Comma-separated .rom files to track as tools");
  record->add_option("--output", re.output, "Recording file")->required();
  record->add_flag("--overwrite", re.overwrite, "Replace an existing recording (default: refused)");
  addSeedOption(record, &re.seed);
  table.add(record, "record", [re_ptr] { return runRecord(*re_ptr); });
}

}  // namespace romscope::app
