// analyze, accuracy and demo: their options and runners (cli_command.h).
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"

namespace romscope::app {

namespace {

void addAnalyze(CLI::App& cli, CommandTable& table) {
  const auto an_ptr = std::make_shared<AnalyzeOptions>();
  AnalyzeOptions& an = *an_ptr;
  auto* analyze =
      cli.add_subcommand("analyze", "Joint angles from a labeled TRC or C3D marker file");
  analyze->add_option("file", an.trc_path, "TRC or C3D marker file")->required();
  analyze->add_option("--distal", an.distal,
                      "Carrier on the moving segment (TRC labels NAME_1, NAME_2, … or the marker "
                      "set's labels); with --joint and a marker set or calibration: chosen");
  analyze->add_option("--proximal", an.proximal,
                      "Carrier on the reference segment (two-carrier mode)");
  auto* seq = analyze->add_option("--sequence", an.sequence,
                                  "Euler sequence, e.g. ZYX (intrinsic, left to right)");
  auto* joint = analyze->add_option("--joint", an.joint,
                                    "neck, waist, shoulder, elbow, wrist, hip, knee, ankle");
  auto* side = analyze->add_option("--side", an.side, "left or right (with --joint)");
  analyze->add_option("--mode", an.mode,
                      "isb (ISB sequence, default) or paper (single-carrier Z-Y-X), with --joint");
  analyze
      ->add_option("--neutral-frames", an.neutral_frames,
                   "Frames at the start averaged as the neutral pose (default: 1 s)")
      ->check(finiteIn(1, 1e7));
  analyze->add_option("--carriers,--markerset", an.carriers_path,
                      "Carrier definitions or marker set (JSON); default: the neutral window's "
                      "marker layout");
  analyze->add_option("--calibration", an.calibration_path,
                      "CAL.json from `romscope calibrate`: ISB angles between anatomical frames");
  analyze
      ->add_option("--zero", an.zero,
                   "With --calibration: anatomical (default; a straight knee reads 0) or "
                   "static (relative to the static trial's pose)")
      ->check(CLI::IsMember({"anatomical", "static"}));
  analyze->add_option("--neutral-from", an.neutral_from,
                      "Static trial (TRC or C3D): the carrier layout and the neutral come from it");
  analyze
      ->add_option("--max-residual-mm", an.max_residual_mm,
                   "Carrier fit residual above which a frame is invalid (default 2 mm, or the "
                   "calibration's gate)")
      ->check(finiteIn(0.01, 100, "mm"));
  analyze->add_option("--output", an.output, "Angle CSV, '-' for standard output")->required();
  analyze->add_option("--solver", an.solver, "closed-form (default) or gauss-newton");
  analyze->add_flag("--allow-truncated", an.allow_truncated,
                    "Read a TRC or C3D that holds fewer frames than its header says (warned)");
  addNoiseOption(analyze, &an.noise_mm,
                 "Marker noise, 3D RMS mm, for the predicted SD (default 0.25)");
  seq->excludes(joint);
  joint->excludes(seq);
  side->needs(joint);
  joint->needs(side);
  table.add(analyze, "analyze", [an_ptr] {
    if (!an_ptr->sequence && !an_ptr->joint)
      throw UsageError("give --sequence SEQ or --joint J --side S");
    return runAnalyze(*an_ptr);
  });
}

void addAccuracy(CLI::App& cli, CommandTable& table) {
  const auto ac_ptr = std::make_shared<AccuracyOptions>();
  AccuracyOptions& ac = *ac_ptr;
  auto* accuracy =
      cli.add_subcommand("accuracy", "The paper's protractor accuracy protocol, in simulation");
  accuracy->add_flag("--json", ac.json, "Print JSON instead of a table");
  accuracy
      ->add_option("--setup", ac.setup,
                   "recommended (4-marker carrier, closed form, functional axis; default) or "
                   "paper (its 3-marker triangle, Gauss-Newton, no calibration)")
      ->check(CLI::IsMember({"recommended", "paper"}));
  accuracy
      ->add_option("--noise-model", ac.noise_model,
                   "polaris (volumetric distortion + AR(1) jitter; default) or white")
      ->check(CLI::IsMember({"polaris", "white"}));
  addNoiseOption(accuracy, &ac.noise_mm,
                 "white model: 3D RMS mm per marker and frame (default 0.25)");
  accuracy
      ->add_option("--distortion-mm", ac.distortion_mm,
                   "polaris: distortion field, 3D RMS mm over the volume (default 0.25)")
      ->check(finiteIn(0, 10, "mm"));
  accuracy
      ->add_option("--correlation-mm", ac.correlation_mm,
                   "polaris: the field's correlation length, mm (default 300)")
      ->check(finiteIn(1, 10000, "mm"));
  accuracy
      ->add_option("--jitter-mm", ac.jitter_mm,
                   "polaris: frame-to-frame jitter, 3D RMS mm per marker (default 0.08)")
      ->check(finiteIn(0, 10, "mm"));
  accuracy
      ->add_option("--jitter-tau-s", ac.jitter_tau_s,
                   "polaris: jitter AR(1) time constant, s; 0 = white (default 0.1)")
      ->check(finiteIn(0, 10, "s"));
  accuracy
      ->add_option("--max-misalignment-deg", ac.max_misalignment_deg,
                   "Protractor axis off the carrier axis, random 0..max per trial (default 2)")
      ->check(finiteIn(0, 45, "°"));
  accuracy
      ->add_option("--calibration", ac.calibration,
                   "Groups A-C: none, landmarks or functional (default: the set-up's)")
      ->check(CLI::IsMember({"none", "landmarks", "functional"}));
  accuracy->add_option("--window-s", ac.window_s, "Still window, s (default 1)")
      ->check(finiteIn(0.05, 60, "s"));
  accuracy->add_option("--trials", ac.trials, "Trials per group (default 10)")
      ->check(finiteIn(1, 1000));
  addSeedOption(accuracy, &ac.seed, "Random seed");
  table.add(accuracy, "accuracy", [ac_ptr] { return runAccuracy(*ac_ptr); });
}

}  // namespace

void addAnalysisCommands(CLI::App& cli, CommandTable& table) {
  addAnalyze(cli, table);
  addAccuracy(cli, table);
  const auto de_ptr = std::make_shared<DemoOptions>();
  DemoOptions& de = *de_ptr;
  auto* demo =
      cli.add_subcommand("demo", "A simulated exam, analysed live, as a table in the terminal");
  demo->add_option("--joint", de.joint, "Joint to examine (default elbow)");
  demo->add_option("--side", de.side, "left or right (default right)");
  demo->add_option("--speed", de.speed, "1 = real time (default), 0 = as fast as possible")
      ->check(finiteIn(0, 100));
  addSeedOption(demo, &de.seed, "Random seed of the simulated subject");
  table.add(demo, "demo", [de_ptr] { return runDemo(*de_ptr); });
}

}  // namespace romscope::app
