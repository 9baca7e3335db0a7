// calibrate and synth: their options and runners (cli_command.h).
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"

namespace romscope::app {

void addCalibrationCommands(CLI::App& cli, CommandTable& table) {
  const auto ca_ptr = std::make_shared<CalibrateOptions>();
  CalibrateOptions& ca = *ca_ptr;
  auto* calibrate_cmd = cli.add_subcommand(
      "calibrate", "Anatomical calibration (CAST) from a static trial and functional trials");
  calibrate_cmd
      ->add_option("static", ca.static_path,
                   "Static trial (TRC or C3D), or a pointer session recording (.rsrec)")
      ->required();
  calibrate_cmd
      ->add_option("--markerset", ca.markerset_path,
                   "Marker set (JSON): carriers with labels, segment, side; landmarks")
      ->required();
  calibrate_cmd->add_option("--functional", ca.functional,
                            "JOINT_SIDE=FILE: hip/shoulder (SCoRE centre) or knee/elbow (SARA "
                            "axis), e.g. hip_right=circles.trc; repeatable");
  calibrate_cmd
      ->add_option("--still-mm", ca.still_tolerance_mm,
                   "Static trial: a still frame keeps every marker within this of its "
                   "median (default 5)")
      ->check(finiteIn(0.1, 100, "mm"));
  calibrate_cmd->add_option("--pointer", ca.pointer_path,
                            "Pointer session: the pivot-calibrated pointer (JSON with tip_mm)");
  calibrate_cmd->add_option("--joint", ca.joint, "Pointer session: the joint calibrated");
  calibrate_cmd->add_option("--side", ca.side, "Pointer session: left or right");
  calibrate_cmd->add_option("--output", ca.output, "CAL.json to write")->required();
  calibrate_cmd->add_flag("--allow-truncated", ca.allow_truncated,
                          "Read trials that hold fewer frames than their header says (warned)");
  table.add(calibrate_cmd, "calibrate", [ca_ptr] { return runCalibrate(*ca_ptr); });

  const auto sy_ptr = std::make_shared<SynthOptions>();
  SynthOptions& sy = *sy_ptr;
  auto* synth_cmd = cli.add_subcommand(
      "synth", "Trials of a synthetic subject with misaligned carriers (to try calibrate)");
  synth_cmd->add_option("--joint", sy.joint, "Joint (default knee)");
  synth_cmd->add_option("--side", sy.side, "right (default) or left");
  synth_cmd
      ->add_option("--misalign-deg", sy.misalign_deg,
                   "Carrier misalignment: 0.5-1.5x this, random axis (default 25)")
      ->check(finiteIn(0, 90, "°"));
  addNoiseOption(synth_cmd, &sy.noise_mm, "Marker noise, 3D RMS mm (default 0.25)");
  synth_cmd->add_option("--seconds", sy.seconds, "Motion trial length (default 16)")
      ->check(finiteIn(1, 3600, "s"));
  synth_cmd->add_flag("--functional", sy.functional,
                      "Write a functional trial instead of the joint centre as a landmark");
  addSeedOption(synth_cmd, &sy.seed, "Random seed (default 1)");
  synth_cmd->add_option("--output-dir", sy.output_dir, "Folder to write into")->required();
  table.add(synth_cmd, "synth", [sy_ptr] { return runSynth(*sy_ptr); });
}

}  // namespace romscope::app
