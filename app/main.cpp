// romscope: real-time joint range-of-motion measurement from an NDI Polaris.
// main() only parses the command line and hands over to one subcommand (commands.h).
#include <cstdio>
#include <exception>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/grade_cli.h"
#include "app/number_checks.h"
#include "app/records_cli.h"
#include "app/report_cli.h"
#include "app/sim_command.h"
#include "core/io/output_file.h"

namespace {

using namespace romscope::app;

// measure's outputs (the CSV, the recording) are never its inputs, nor an existing recording
// unless --overwrite: refused before the device is touched.
std::optional<int> measureOutputsRefused(const MeasureOptions& me) {
  const std::vector<romscope::NamedInput> inputs = {
      {me.device, "the --device recording"},
      {me.carriers_path, "--carriers"},
      {me.calibration_path.value_or(""), "--calibration"}};
  try {
    romscope::refuseOverwritingInput(me.output, inputs);
    romscope::refuseOverwritingInput(me.record, inputs);
    if (!me.record.empty() && me.record == me.output)
      throw romscope::OutputRefused("--output and --record name the same file " + me.record);
    romscope::refuseExistingRecording(me.record, me.overwrite);
  } catch (const romscope::OutputRefused& e) {
    std::fprintf(stderr, "romscope measure: %s\n", e.what());
    return kExitUsage;
  }
  return std::nullopt;
}

int run(int argc, char** argv) {
  CLI::App cli{
      "romscope: joint range of motion from an NDI Polaris optical tracker.\n"
      "With no subcommand: the visualiser (a window; without a display, the terminal "
      "live view)"};
  cli.require_subcommand(0, 1);
  GuiOptions gui;
  std::string gui_size;
  cli.add_option("--screenshot", gui.screenshot,
                 "Run the visualiser hidden for --frames frames on the default source and write "
                 "the last frame as PNG");
  auto* gui_frames =
      cli.add_option("--frames", gui.frames, "Frames for --screenshot (default 600 = 10 s)")
          ->check(finiteIn(1, 100000));
  cli.add_option("--size", gui_size, "Window or screenshot size WxH (default 1280x720)");
  cli.add_option("--joint", gui.joint, "Joint the visualiser opens on (default elbow)");
  cli.add_option("--side", gui.side, "left or right (default right)");
  cli.add_option("--calibration", gui.calibration_path,
                 "CAL.json: the visualiser shows anatomical (ISB) angles from the start");
  cli.add_flag("--examiner-calibrates", gui.examiner_calibrates,
               "The built-in emulator's examiner calibrates first (pivot, landmarks, functional "
               "movement; carriers strapped on 25° off), then examines: anatomical angles");
  cli.add_option("--zero", gui.zero, "With --calibration: anatomical (default) or static")
      ->check(CLI::IsMember({"anatomical", "static"}));
  cli.add_option("--db", gui.db, "The subject/exam store (SQLite file or postgresql://…)");
  cli.add_option("--subject", gui.subject, "Open the Subject panel on this subject");
  cli.add_option("--carriers,--markerset", gui.carriers_path,
                 "Carriers JSON or marker set: the carriers on the subject (a marker set's "
                 "segment and side pick the joint's proximal and distal carriers)");
  cli.add_option("--lang", gui.language, "Interface language: en (default) or zh (简体中文)")
      ->check(CLI::IsMember({"en", "zh"}));

  AnalyzeOptions an;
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
  analyze
      ->add_option("--noise-mm", an.noise_mm,
                   "Marker noise, 3D RMS mm, for the predicted SD (default 0.25)")
      ->check(finiteIn(0, 10, "mm"));
  seq->excludes(joint);
  joint->excludes(seq);
  side->needs(joint);
  joint->needs(side);

  AccuracyOptions ac;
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
  accuracy
      ->add_option("--noise-mm", ac.noise_mm,
                   "white model: 3D RMS mm per marker and frame (default 0.25)")
      ->check(finiteIn(0, 10, "mm"));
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
  accuracy->add_option("--seed", ac.seed, "Random seed")->check(finiteIn(0, 4294967295));

  DemoOptions de;
  auto* demo =
      cli.add_subcommand("demo", "A simulated exam, analysed live, as a table in the terminal");
  demo->add_option("--joint", de.joint, "Joint to examine (default elbow)");
  demo->add_option("--side", de.side, "left or right (default right)");
  demo->add_option("--speed", de.speed, "1 = real time (default), 0 = as fast as possible")
      ->check(finiteIn(0, 100));
  demo->add_option("--seed", de.seed, "Random seed of the simulated subject")
      ->check(finiteIn(0, 4294967295));

  MeasureOptions me;
  auto* measure = cli.add_subcommand(
      "measure", "Live joint angles from a tracker, the emulator or a recording");
  measure
      ->add_option("--device", me.device,
                   "Serial path, tcp://HOST:PORT, sim (built-in emulator) or a recording")
      ->required();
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
  measure
      ->add_option("--replay-speed", me.replay_speed,
                   "Recordings: 1 = real time (default), 0 = as fast as possible")
      ->check(finiteIn(0, 1000));
  measure->add_option("--seed", me.seed, "Emulator seed (--device sim)")
      ->check(finiteIn(0, 4294967295));
  measure->add_option("--igtl", me.igtl,
                      "Stream over OpenIGTLink (3D Slicer) on [HOST:]PORT, e.g. 18944; binds "
                      "127.0.0.1 (loopback only) unless HOST is given (0.0.0.0: every interface)");
  measure
      ->add_option("--igtl-rate", me.igtl_rate,
                   "With --igtl: at most this many frames per second (default: every frame)")
      ->check(finiteIn(0, 1000, "Hz"));

  addMeasureRecordOptions(measure, &me);
  RecordsCli records;
  addRecordsCommands(cli, &records);
  GradeOptions grade_options;
  auto* grade = addGradeCommand(cli, &grade_options);
  ReportOptions report_options;
  auto* report = addReportCommand(cli, &report_options);
  VerifyOptions verify_options;
  auto* verify = addVerifyCommand(cli, &verify_options);

  PivotOptions pv;
  auto* pivot = cli.add_subcommand(
      "pivot", "Pivot calibration of a pointer: its tip in a divot while it is rotated");
  pivot
      ->add_option("--device", pv.device,
                   "Serial path, tcp://HOST:PORT, sim (built-in emulator) or a recording")
      ->required();
  pivot->add_option("--pointer", pv.pointer_path, "Pointer definition (JSON, markers_mm)")
      ->required();
  pivot->add_option("--seconds", pv.seconds, "How long to collect (default 15)")
      ->check(finiteIn(0.5, 3600, "s"));
  pivot->add_option("--output", pv.output, "Pointer JSON to write, with tip_mm")->required();
  pivot->add_option("--tool", pv.tool, ".rom file: the Polaris tracks the pointer as a tool");
  pivot
      ->add_option("--replay-speed", pv.replay_speed,
                   "Recordings: 0 = as fast as possible (default), 1 = real time")
      ->check(finiteIn(0, 1000));
  pivot->add_option("--seed", pv.seed, "Emulator seed (--device sim)")
      ->check(finiteIn(0, 4294967295));
  mseq->excludes(mjoint);
  mjoint->excludes(mseq);
  mside->needs(mjoint);
  mjoint->needs(mside);

  RecordOptions re;
  auto* record = cli.add_subcommand("record", "Record raw tracker frames");
  record->add_option("--device", re.device, "Serial path, tcp://HOST:PORT or sim")->required();
  record->add_option("--seconds", re.seconds, "How long to record (default 10)")
      ->check(finiteIn(0.1, 86400, "s"));
  record->add_option("--tools", re.tools, "Comma-separated .rom files to track as tools");
  record->add_option("--output", re.output, "Recording file")->required();
  record->add_flag("--overwrite", re.overwrite, "Replace an existing recording (default: refused)");
  record->add_option("--seed", re.seed, "Emulator seed (--device sim)")
      ->check(finiteIn(0, 4294967295));

  CalibrateOptions ca;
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

  SynthOptions sy;
  auto* synth_cmd = cli.add_subcommand(
      "synth", "Trials of a synthetic subject with misaligned carriers (to try calibrate)");
  synth_cmd->add_option("--joint", sy.joint, "Joint (default knee)");
  synth_cmd->add_option("--side", sy.side, "right (default) or left");
  synth_cmd
      ->add_option("--misalign-deg", sy.misalign_deg,
                   "Carrier misalignment: 0.5-1.5x this, random axis (default 25)")
      ->check(finiteIn(0, 90, "°"));
  synth_cmd->add_option("--noise-mm", sy.noise_mm, "Marker noise, 3D RMS mm (default 0.25)")
      ->check(finiteIn(0, 10, "mm"));
  synth_cmd->add_option("--seconds", sy.seconds, "Motion trial length (default 16)")
      ->check(finiteIn(1, 3600, "s"));
  synth_cmd->add_flag("--functional", sy.functional,
                      "Write a functional trial instead of the joint centre as a landmark");
  synth_cmd->add_option("--seed", sy.seed, "Random seed (default 1)")
      ->check(finiteIn(0, 4294967295));
  synth_cmd->add_option("--output-dir", sy.output_dir, "Folder to write into")->required();

  ExportOptions ex;
  auto* exporter =
      cli.add_subcommand("export", "Label a recording's markers to carriers and write TRC or C3D");
  exporter->add_option("file", ex.recording, "Recording")->required();
  exporter->add_option("--trc", ex.trc, "Marker file output (.trc or .c3d)")->required();
  exporter
      ->add_option("--carriers,--markerset", ex.carriers_path,
                   "Carrier definitions or marker set (JSON, with markers_mm)")
      ->required();

  ConvertOptions cv;
  auto* convert = cli.add_subcommand(
      "convert", "Convert marker files by extension: C3D <-> TRC, or a recording to either");
  convert->add_option("input", cv.input, "Input: .c3d, .trc or .rsrec")->required();
  convert->add_option("output", cv.output, "Output: .trc or .c3d")->required();
  convert->add_option("--carriers,--markerset", cv.carriers_path,
                      "With a recording: carrier definitions or marker set (JSON, with "
                      "markers_mm), as export takes");
  convert->add_flag("--allow-truncated", cv.allow_truncated,
                    "Read a TRC or C3D that holds fewer frames than its header says (warned)");

  MakeRomOptions mr;
  auto* make_rom = cli.add_subcommand(
      "make-rom", "Write a carrier as an NDI tool definition (.rom) for --tools");
  make_rom->add_option("--carriers", mr.carriers_path, "Carrier definitions (JSON)")->required();
  make_rom->add_option("--carrier", mr.carrier, "Carrier name")->required();
  make_rom->add_option("--output", mr.output, ".rom file to write")->required();

  SimOptions si;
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
  simulator->add_option("--seed", si.seed, "Random seed")->check(finiteIn(0, 4294967295));
  simulator->add_option("--seconds", si.seconds, "Stop after this long (default: Ctrl-C)")
      ->check(finiteIn(0, 86400, "s"));
  simulator->add_option("--truth", si.truth_csv,
                        "Write the ground truth per reported frame to this CSV");
  simulator->add_option("--noise-mm", si.noise_mm, "White marker noise, 3D RMS mm (default 0.25)")
      ->check(finiteIn(0, 10, "mm"));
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

  BenchRenderOptions br;
  std::string bench_size;
  auto* bench = cli.add_subcommand("bench", "Benchmarks of the visualiser");
  bench->require_subcommand(1);
  auto* bench_render = bench->add_subcommand(
      "render", "Render the visualiser offscreen on the live emulator and time its frames");
  bench_render->add_option("--frames", br.frames, "Frames to time (default 600)")
      ->check(finiteIn(1, 1000000));
  bench_render->add_option("--size", bench_size, "Size WxH (default 1280x720)");
  bench_render->add_flag("--json", br.json, "Print one JSON object");
  bench_render->add_flag("--window", br.window,
                         "Draw into a real window and end each frame at its buffer swap "
                         "(default: the offscreen target, ending at glFinish)");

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
    return runAnalyze(an);
  }
  if (const auto code = runRecordsCommand(records)) return *code;
  if (*grade) return runGrade(grade_options);
  if (*report) return runReport(report_options);
  if (*verify) return runVerify(verify_options);
  if (*accuracy) return runAccuracy(ac);
  if (*measure) {
    if (const auto refused = measureOutputsRefused(me)) return *refused;
    return runMeasure(me);
  }
  if (*pivot) return runPivot(pv);
  if (*record) return runRecord(re);
  if (*exporter) return runExport(ex);
  if (*convert) return runConvert(cv);
  if (*calibrate_cmd) return runCalibrate(ca);
  if (*synth_cmd) return runSynth(sy);
  if (*make_rom) return runMakeRom(mr);
  if (*simulator) {
    if (!si.pty && si.tcp.empty() && tcp->count() == 0 && si.write_static.empty()) {
      std::fprintf(stderr, "romscope sim: give --pty or --tcp HOST:PORT (or --write-static DIR)\n");
      return kExitUsage;
    }
    if (tcp->count() > 0 && si.tcp.empty()) si.tcp = "127.0.0.1:8765";
    return runSim(si);
  }
  if (*demo) return runDemo(de);
  if (*bench_render) {
    if (!bench_size.empty() && !parseSize(bench_size, &br.width, &br.height)) {
      std::fprintf(stderr, "romscope bench render: --size wants WxH, e.g. 1280x720 (got \"%s\")\n",
                   bench_size.c_str());
      return kExitUsage;
    }
    return runBenchRender(br);
  }
  if (!gui_size.empty() && !parseSize(gui_size, &gui.width, &gui.height)) {
    std::fprintf(stderr, "romscope: --size wants WxH between 320x240 and 8192x8192 (got \"%s\")\n",
                 gui_size.c_str());
    return kExitUsage;
  }
  if (gui.screenshot.empty() && gui_frames->count() > 0) {
    std::fprintf(stderr, "romscope: --frames goes with --screenshot\n");
    return kExitUsage;
  }
  return runGui(gui);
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
