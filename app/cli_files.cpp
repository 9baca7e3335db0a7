// export, convert and make-rom: their options and runners (cli_command.h).
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"

namespace romscope::app {

void addFileCommands(CLI::App& cli, CommandTable& table) {
  const auto ex_ptr = std::make_shared<ExportOptions>();
  ExportOptions& ex = *ex_ptr;
  auto* exporter =
      cli.add_subcommand("export", "Label a recording's markers to carriers and write TRC or C3D");
  exporter->add_option("file", ex.recording, "Recording")->required();
  exporter->add_option("--trc", ex.trc, "Marker file output (.trc or .c3d)")->required();
  exporter
      ->add_option("--carriers,--markerset", ex.carriers_path,
                   "Carrier definitions or marker set (JSON, with markers_mm)")
      ->required();
  table.add(exporter, "export", [ex_ptr] { return runExport(*ex_ptr); });

  const auto cv_ptr = std::make_shared<ConvertOptions>();
  ConvertOptions& cv = *cv_ptr;
  auto* convert = cli.add_subcommand(
      "convert", "Convert marker files by extension: C3D <-> TRC, or a recording to either");
  convert->add_option("input", cv.input, "Input: .c3d, .trc or .rsrec")->required();
  convert->add_option("output", cv.output, "Output: .trc or .c3d")->required();
  convert->add_option("--carriers,--markerset", cv.carriers_path,
                      "With a recording: carrier definitions or marker set (JSON, with "
                      "markers_mm), as export takes");
  convert->add_flag("--allow-truncated", cv.allow_truncated,
                    "Read a TRC or C3D that holds fewer frames than its header says (warned)");
  table.add(convert, "convert", [cv_ptr] { return runConvert(*cv_ptr); });

  const auto mr_ptr = std::make_shared<MakeRomOptions>();
  MakeRomOptions& mr = *mr_ptr;
  auto* make_rom = cli.add_subcommand(
      "make-rom", "Write a carrier as an NDI tool definition (.rom) for --tools");
  make_rom->add_option("--carriers", mr.carriers_path, "Carrier definitions (JSON)")->required();
  make_rom->add_option("--carrier", mr.carrier, "Carrier name")->required();
  make_rom->add_option("--output", mr.output, ".rom file to write")->required();
  table.add(make_rom, "make-rom", [mr_ptr] { return runMakeRom(*mr_ptr); });
}

}  // namespace romscope::app
