// sim: the built-in emulator's options and runner (cli_command.h).
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"
#include "app/sim_command.h"

namespace romscope::app {

void addSimCommand(CLI::App& cli, CommandTable& table) {
  const auto si_ptr = std::make_shared<SimOptions>();
  SimOptions& si = *si_ptr;
  auto* simulator =
      cli.add_subcommand("sim", "The built-in Polaris emulator on a pseudo-terminal or TCP");
  auto* pty = simulator->add_flag("--pty", si.pty,
                                  "Serve on a pseudo-terminal (its path is the first output line)");
  auto* tcp =
      simulator
          ->add_option("--tcp", si.tcp,
                       "Serve on TCP HOST:PORT (default 127.0.0.1:8765, loopback only: name "
                       "0.0.0.0:PORT or an interface's address to serve the network; port "
                       "0 picks one)")
          ->expected(0, 1)
          ->default_str("127.0.0.1:8765");
  pty->excludes(tcp);
  simulator->add_option("--joint", si.joint, "Joint the subject exercises (default elbow)");
  simulator->add_option("--side", si.side, "left or right (default right)");
  simulator->add_option("--carriers", si.carriers_path,
                        "Carrier definitions with \"proximal\" and \"distal\"");
  addSeedOption(simulator, &si.seed, "Random seed");
  simulator->add_option("--seconds", si.seconds, "Stop after this long (default: Ctrl-C)")
      ->check(finiteIn(0, 86400, "s"));
  simulator->add_option("--truth", si.truth_csv,
                        "Write the ground truth per reported frame to this CSV");
  addNoiseOption(simulator, &si.noise_mm, "White marker noise, 3D RMS mm (default 0.25)");
  simulator
      ->add_option("--distortion-mm", si.distortion_mm,
                   "Smooth systematic distortion amplitude, mm")
      ->check(finiteIn(0, 10, "mm"));
  simulator->add_option("--corrupt", si.corrupt, "Probability of a corrupted reply")
      ->check(finiteIn(0, 1));
  simulator->add_option("--line-noise", si.line_noise, "Probability of noise bytes before a reply")
      ->check(finiteIn(0, 1));
  simulator->add_option("--stall", si.stall, "Probability of a stalled reply")
      ->check(finiteIn(0, 1));
  simulator->add_option("--stall-ms", si.stall_ms, "Length of a stall (default 200 ms)")
      ->check(finiteIn(0, 60000, "ms"));
  simulator
      ->add_option("--disconnect-after", si.disconnect_after,
                   "Drop the link this many seconds into tracking")
      ->check(finiteIn(0, 86400, "s"));
  simulator->add_flag("--broken-bx", si.broken_bx,
                      "Every BX reply with a wrong CRC (a firmware that mishandles BX; TX works)");
  simulator
      ->add_option("--misalign-deg", si.misalign_deg,
                   "Carriers strapped on 0.5–1.5× this off the anatomy, random axis from "
                   "--seed (default 25)")
      ->check(finiteIn(0, 90, "°"));
  simulator
      ->add_option("--reach-percent", si.reach_percent,
                   "The subject reaches this % of the normal range in each direction (default "
                   "90; less: an injured joint)")
      ->check(finiteIn(5, 100, "%"));
  simulator->add_option("--write-static", si.write_static,
                        "Write DIR/markerset.json and DIR/static.trc (landmarks, 2 mm skin "
                        "error) for romscope calibrate; serve only with --pty/--tcp");
  simulator->add_option("--pointer", si.pointer_path,
                        "Pointer JSON: the examiner pivots it in a divot (romscope pivot)");
  simulator->add_flag("--calibration-session", si.calibration_session,
                      "The examiner calibrates first: pivot, landmarks touched with the pointer, "
                      "the functional movement, then the exam");
  table.add(simulator, "sim", [si_ptr, tcp] {
    if (!si_ptr->pty && si_ptr->tcp.empty() && tcp->count() == 0 && si_ptr->write_static.empty())
      throw UsageError("give --pty or --tcp HOST:PORT (or --write-static DIR)");
    if (tcp->count() > 0 && si_ptr->tcp.empty()) si_ptr->tcp = "127.0.0.1:8765";
    return runSim(*si_ptr);
  });
}

}  // namespace romscope::app
