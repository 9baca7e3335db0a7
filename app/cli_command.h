#pragma once
// The command line, defined per command: each family's add function (cli_*.cpp) declares its
// subcommands and their options on the CLI11 app and registers how each one runs. main() parses
// once and runs the chosen command through the one guard (command_guard.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace romscope::app {

// One subcommand and its runner. run checks what CLI11 cannot, then calls the command's entry
// point (commands.h); it throws (UsageError, romscope::Error) rather than printing.
struct Command {
  CLI::App* app = nullptr;  // null: the visualiser, run when no subcommand is given
  std::string name;         // as messages name it: "analyze", "bench render"; "" = the visualiser
  std::function<int()> run;
};

class CommandTable {
 public:
  void add(CLI::App* app, std::string name, std::function<int()> run);
  // The visualiser: what runs without a subcommand.
  void setDefault(std::function<int()> run);
  // The command CLI11 parsed (a leaf subcommand), else the default.
  const Command& chosen() const;

 private:
  std::vector<Command> commands_;
  Command default_;
};

// The option blocks several commands share, each defined once: its name, its check and, where
// the commands agree, its help text. Each returns the option for ->required() and the like.
// --device PATH|tcp://HOST:PORT|sim|FILE.rsrec, required.
CLI::Option* addDeviceOption(CLI::App* command, std::string* device,
                             const std::string& help =
                                 "Serial path, tcp://HOST:PORT, sim "
                                 "(built-in emulator) or a recording");
// --seed: a 32-bit seed (0 to 4294967295).
CLI::Option* addSeedOption(CLI::App* command, unsigned* seed,
                           const std::string& help = "Emulator seed (--device sim)");
// --noise-mm: marker noise as a 3D RMS in mm (core/tracking/marker_noise.h), 0 to 10.
CLI::Option* addNoiseOption(CLI::App* command, double* noise_mm, const std::string& help);
CLI::Option* addNoiseOption(CLI::App* command, std::optional<double>* noise_mm,
                            const std::string& help);
// --replay-speed: a recording's pace, 0 (as fast as possible) to 1000 × real time.
CLI::Option* addReplaySpeedOption(CLI::App* command, double* speed, const std::string& help);

// The families, in the order `romscope --help` lists their subcommands.
void addVisualiserOptions(CLI::App& cli, CommandTable& table);  // the root's own options
void addAnalysisCommands(CLI::App& cli, CommandTable& table);   // analyze, accuracy, demo
void addMeasureCommand(CLI::App& cli, CommandTable& table);
void addStoreCommands(CLI::App& cli, CommandTable& table);  // subject … db, grade, report, verify
void addDeviceCommands(CLI::App& cli, CommandTable& table);       // pivot, record
void addCalibrationCommands(CLI::App& cli, CommandTable& table);  // calibrate, synth
void addFileCommands(CLI::App& cli, CommandTable& table);         // export, convert, make-rom
void addSimCommand(CLI::App& cli, CommandTable& table);
void addBenchCommand(CLI::App& cli, CommandTable& table);

}  // namespace romscope::app
