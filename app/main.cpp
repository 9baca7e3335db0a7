// romscope: real-time joint range-of-motion measurement from an NDI Polaris.
// main() only parses the command line and hands over to one subcommand (commands.h).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace {

using namespace romscope::app;

int run(int argc, char** argv) {
  CLI::App cli{"romscope: joint range of motion from an NDI Polaris optical tracker"};
  cli.require_subcommand(0, 1);

  AnalyzeOptions an;
  auto* analyze = cli.add_subcommand("analyze", "Joint angles from a labeled TRC marker file");
  analyze->add_option("file", an.trc_path, "TRC marker file")->required();
  analyze
      ->add_option("--distal", an.distal,
                   "Carrier on the moving segment (TRC labels NAME_1, NAME_2, …)")
      ->required();
  analyze->add_option("--proximal", an.proximal,
                      "Carrier on the reference segment (two-carrier mode)");
  auto* seq = analyze->add_option("--sequence", an.sequence,
                                  "Euler sequence, e.g. ZYX (intrinsic, left to right)");
  auto* joint = analyze->add_option("--joint", an.joint,
                                    "neck, waist, shoulder, elbow, wrist, hip, knee, ankle");
  auto* side = analyze->add_option("--side", an.side, "left or right (with --joint)");
  analyze->add_option("--mode", an.mode,
                      "isb (ISB sequence, default) or paper (single-carrier Z-Y-X), with --joint");
  analyze->add_option("--neutral-frames", an.neutral_frames,
                      "Frames at the start averaged as the neutral pose (default: 1 s)");
  analyze->add_option("--carriers", an.carriers_path,
                      "Carrier definitions (JSON); default: the neutral window's marker layout");
  analyze->add_option("--output", an.output, "Angle CSV, '-' for standard output")->required();
  analyze->add_option("--solver", an.solver, "closed-form (default) or gauss-newton");
  analyze->add_option("--noise-mm", an.noise_mm,
                      "Marker noise, 3D RMS mm, for the predicted SD (default 0.25)");
  seq->excludes(joint);
  joint->excludes(seq);
  side->needs(joint);
  joint->needs(side);

  AccuracyOptions ac;
  auto* accuracy =
      cli.add_subcommand("accuracy", "The paper's protractor accuracy protocol, in simulation");
  accuracy->add_flag("--json", ac.json, "Print JSON instead of a table");
  accuracy->add_option("--noise-mm", ac.noise_mm,
                       "Marker noise, 3D RMS mm per marker and frame (default 0.25)");
  accuracy->add_option("--trials", ac.trials, "Trials per group (default 10)")
      ->check(CLI::Range(1, 1000));
  accuracy->add_option("--seed", ac.seed, "Random seed");

  DemoOptions de;
  auto* demo = cli.add_subcommand(
      "demo", "A simulated exam, analysed live (the default with no subcommand)");
  demo->add_option("--joint", de.joint, "Joint to examine (default elbow)");
  demo->add_option("--side", de.side, "left or right (default right)");
  demo->add_option("--speed", de.speed, "1 = real time (default), 0 = as fast as possible")
      ->check(CLI::Range(0.0, 100.0));
  demo->add_option("--seed", de.seed, "Random seed of the simulated subject");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (*analyze) {
    if (!an.sequence && !an.joint) {
      std::fprintf(stderr, "romscope analyze: give --sequence SEQ or --joint J --side S\n");
      return kExitUsage;
    }
    if (an.noise_mm < 0) {
      std::fprintf(stderr, "romscope analyze: --noise-mm must be ≥ 0\n");
      return kExitUsage;
    }
    return runAnalyze(an);
  }
  if (*accuracy) return runAccuracy(ac);
  return runDemo(de);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope: %s\n", e.what());
    return kExitData;
  }
}
