// measure: its options, the check of its outputs and its runner (cli_command.h).
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/number_checks.h"
#include "app/records_cli.h"
#include "core/io/output_file.h"

namespace romscope::app {

namespace {

// measure's outputs (the CSV, the recording) are never its inputs, nor an existing recording
// unless --overwrite: refused (OutputRefused, a usage error) before the device is touched.
void refuseMeasureOutputs(const MeasureOptions& me) {
  const std::vector<NamedInput> inputs = {{me.device, "the --device recording"},
                                          {me.carriers_path, "--carriers"},
                                          {me.calibration_path.value_or(""), "--calibration"}};
  refuseOverwritingInput(me.output, inputs);
  refuseOverwritingInput(me.record, inputs);
  if (!me.record.empty() && me.record == me.output)
    throw OutputRefused("--output and --record name the same file " + me.record);
  refuseExistingRecording(me.record, me.overwrite);
}

}  // namespace

void addMeasureCommand(CLI::App& cli, CommandTable& table) {
  const auto me_ptr = std::make_shared<MeasureOptions>();
  MeasureOptions& me = *me_ptr;
  auto* measure = cli.add_subcommand(
      "measure", "Live joint angles from a tracker, the emulator or a recording");
  addDeviceOption(measure, &me.device);
  measure->add_option("--carriers,--markerset", me.carriers_path,
                      "Carrier definitions or marker set (JSON); not with --calibration");
  measure->add_option("--distal", me.distal,
                      "Carrier on the moving segment (required without --calibration)");
  measure->add_option("--calibration", me.calibration_path,
                      "CAL.json: angles between anatomical frames; its carriers for --joint");
  measure->add_option("--zero", me.zero, "With --calibration: anatomical (default) or static")
      ->check(CLI::IsMember({"anatomical", "static"}));
  measure
      ->add_option("--max-residual-mm", me.max_residual_mm,
                   "Carrier fit gate, mm (default: the calibration's)")
      ->check(finiteIn(0.01, 100, "mm"));
  measure
      ->add_option("--misalign-deg", me.misalign_deg,
                   "--device sim: carriers strapped on this far off the anatomy (default 25)")
      ->check(finiteIn(0, 90, "°"));
  measure
      ->add_option("--reach-percent", me.reach_percent,
                   "--device sim: the subject reaches this % of the normal range in each "
                   "direction (default 90; less: an injured joint)")
      ->check(finiteIn(5, 100, "%"));
  measure->add_option("--proximal", me.proximal,
                      "Carrier on the reference segment (two-carrier mode)");
  auto* mseq = measure->add_option("--sequence", me.sequence, "Euler sequence, e.g. ZYX");
  auto* mjoint = measure->add_option("--joint", me.joint,
                                     "neck, waist, shoulder, elbow, wrist, hip, knee, ankle");
  auto* mside = measure->add_option("--side", me.side, "left or right (with --joint)");
  measure->add_option("--mode", me.mode, "isb (default) or paper, with --joint");
  measure
      ->add_option("--neutral-seconds", me.neutral_seconds,
                   "Seconds at the start averaged as the neutral pose (default 2)")
      ->check(finiteIn(0.1, 60, "s"));
  measure
      ->add_option("--seconds", me.seconds,
                   "Stop this long after the first tracked frame (default: Ctrl-C)")
      ->check(finiteIn(0, 86400, "s"));
  measure->add_option("--tools", me.tools,
                      "Comma-separated .rom files tracked by the Polaris: the first is the distal "
                      "carrier, the second the proximal");
  measure->add_option("--output", me.output, "Angle CSV, '-' for standard output")->required();
  measure->add_option("--record", me.record, "Also record every raw frame to this file");
  addReplaySpeedOption(measure, &me.replay_speed,
                       "Recordings: 1 = real time (default), 0 = as fast as possible");
  addSeedOption(measure, &me.seed);
  measure->add_option("--igtl", me.igtl,
                      "Stream over OpenIGTLink (3D Slicer) on [HOST:]PORT, e.g. 18944; binds "
                      "127.0.0.1 (loopback only) unless HOST is given (0.0.0.0: every interface)");
  measure
      ->add_option("--igtl-rate", me.igtl_rate,
                   "With --igtl: at most this many frames per second (default: every frame)")
      ->check(finiteIn(0, 1000, "Hz"));

  addMeasureRecordOptions(measure, &me);
  mseq->excludes(mjoint);
  mjoint->excludes(mseq);
  mside->needs(mjoint);
  mjoint->needs(mside);
  table.add(measure, "measure", [me_ptr] {
    refuseMeasureOutputs(*me_ptr);
    return runMeasure(*me_ptr);
  });
}

}  // namespace romscope::app
