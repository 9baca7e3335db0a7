// romscope calibrate: the anatomical calibration (CAST) of a marker set from a static trial and
// functional trials, or from a recorded pointer session (.rsrec), written as CAL.json
// (core/calibration).
#include <cstdio>
#include <ctime>
#include <string>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/calibration/calibration.h"
#include "core/calibration/calibration_error.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/pointer_file.h"
#include "core/calibration/pointer_session.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"
#include "core/io/marker_set.h"
#include "core/io/output_file.h"
#include "core/io/recording.h"
#include "core/io/sha256.h"
#include "core/io/trc.h"
#include "core/io/utc_time.h"
#include "core/measure/frame_observer.h"

namespace romscope::app {
namespace {

bool isRecordingPath(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot != std::string::npos && path.substr(dot) == ".rsrec";
}

// Static and functional trials are TRC or C3D files. A static recording without a pointer is
// refused with the alternatives; a functional one converts (its carriers label by layout).
TrcData readTrial(const std::string& path, bool functional = false, bool allow_truncated = false) {
  if (isRecordingPath(path) && functional)
    throw InputError(path,
                     "functional trials are TRC or C3D files: convert it first (romscope "
                     "convert FILE.rsrec OUT.trc --markerset SET.json)");
  if (isRecordingPath(path))
    throw InputError(path,
                     "a Polaris recording holds unlabelled strays: the carriers' markers can be "
                     "told apart by their layouts, skin markers on the landmarks cannot. Calibrate "
                     "from a pointer session instead (romscope calibrate SESSION.rsrec --markerset "
                     "SET.json --pointer POINTER.json --joint J --side S --output CAL.json), or "
                     "convert it (romscope convert FILE.rsrec OUT.trc --markerset SET.json), label "
                     "the landmark markers in another tool and calibrate the TRC");
  TrcData data = readMarkerFile(path, {allow_truncated});
  if (const std::string w = truncationWarning(data, path); !w.empty())
    std::fprintf(stderr, "romscope calibrate: warning: %s\n", w.c_str());
  return data;
}

// CAL.json never replaces one of the files it is computed from.
void refuseInputs(const CalibrateOptions& o) {
  std::vector<NamedInput> inputs = {{o.static_path, "the static trial"},
                                    {o.markerset_path, "--markerset"},
                                    {o.pointer_path, "--pointer"}};
  for (const std::string& f : o.functional)
    if (const auto eq = f.find('='); eq != std::string::npos)
      inputs.push_back({f.substr(eq + 1), "a --functional trial"});
  refuseOverwritingInput(o.output, inputs);
}

FunctionalTrial parseFunctional(const std::string& arg) {
  const auto eq = arg.find('=');
  const std::string spec = arg.substr(0, eq);
  const auto us = spec.rfind('_');
  if (eq == std::string::npos || us == std::string::npos)
    throw UsageError("--functional " + arg +
                     ": expected JOINT_SIDE=FILE, e.g. hip_right=circles.trc");
  const auto joint = parseJoint(spec.substr(0, us));
  const auto side = parseSide(spec.substr(us + 1));
  if (!joint || !side)
    throw UsageError("--functional " + arg + ": unknown joint or side in \"" + spec + "\"");
  if (*joint != Joint::Hip && *joint != Joint::Shoulder && *joint != Joint::Knee &&
      *joint != Joint::Elbow)
    throw UsageError("--functional " + arg +
                     ": functional trials are for hip and shoulder (SCoRE centre) or knee and "
                     "elbow (SARA axis)");
  FunctionalTrial t;
  t.joint = *joint;
  t.side = *side;
  t.source = arg.substr(eq + 1);
  return t;
}

// Per segment the carrier's misalignment, then every centre's, axis's and landmark's method.
void printSegments(const Calibration& cal) {
  std::printf("%-16s %-10s %14s  %s\n", "segment", "carrier", "misalignment", "anatomical frame");
  for (const auto& s : cal.segments) {
    const std::string name = (s.side ? std::string(sideName(*s.side)) + " " : std::string()) +
                             std::string(segmentName(s.segment));
    std::printf("%-16s %-10s %13.1f°  %s\n", name.c_str(), s.carrier.c_str(), s.misalignment_deg,
                s.method.c_str());
  }
  for (const auto& m : cal.methods)
    std::printf("%-16s %-22s %s (%s)\n", m.item.c_str(), m.method.c_str(), m.quality.c_str(),
                m.source.c_str());
}

void printReport(const Calibration& cal) {
  std::printf(
      "static trial: %.2f s still, carrier fit residual %.3f mm RMS; gate %.2f mm "
      "residual, %.2f mm distance\n",
      cal.static_seconds, cal.static_residual_mm, cal.gate_residual_mm, cal.gate_distance_mm);
  printSegments(cal);
}

void printSession(const PointerSession& session, const std::string& joint_side) {
  const PointerSessionSummary& s = session.summary();
  std::printf(
      "pointer session: %d frames over %.1f s, the pointer seen in %d (%d of them pivoting, not "
      "holds); %s: %zu landmarks held in the guided order\n",
      s.frames, s.duration_s, s.pointer_frames, s.pivot_frames, joint_side.c_str(), s.taken.size());
  std::printf("%-16s %10s %10s %7s\n", "landmark", "taken at", "spread", "frames");
  for (const auto& t : s.taken) {
    const DigitisedLandmark& lm = session.live().landmarks().at(t.key);
    std::printf("%-16s %8.1f s %7.2f mm %7d\n", t.key.c_str(), t.time_s, lm.spread_mm, lm.samples);
  }
  if (s.functional)
    std::printf("functional movement from %.1f s: %d frames, %.1f° of motion\n",
                s.functional_start_s, s.functional_frames, s.functional_span_deg);
}

// The recording's strays labelled to the marker set's carriers and the pointer (FrameObserver,
// as measure and the visualiser label them), replayed through the visualiser's LiveCalibration.
Calibration replaySession(const CalibrateOptions& o, const std::string& joint_side, Joint joint,
                          Side side) {
  const MarkerSet set = loadMarkerSet(o.markerset_path);
  std::vector<CarrierDefinition> defs;
  for (const auto& c : set.carriers) {
    if (!c.hasLayout())
      throw InputError(o.markerset_path,
                       "carrier \"" + c.def.name +
                           "\" has no markers_mm: a recording's strays are labelled to the "
                           "carriers by their layouts, so every carrier needs its markers_mm");
    defs.push_back(c.def);
  }
  const PointerDefinition pointer = loadPointer(o.pointer_path);
  if (!pointer.tip_mm)
    throw InputError(o.pointer_path, "the pointer \"" + pointer.carrier.name +
                                         "\" has no tip_mm: pivot-calibrate it first (romscope "
                                         "pivot --device … --pointer " +
                                         o.pointer_path + " --output " + o.pointer_path + ")");
  const Recording rec = readRecording(o.static_path);
  if (rec.frames.empty()) throw InputError(o.static_path, "holds no complete frame");
  if (rec.truncated || rec.corrupt > 0)
    std::fprintf(stderr, "romscope calibrate: warning: %s: %s%llu corrupt records skipped\n",
                 o.static_path.c_str(), rec.truncated ? "truncated at the end, " : "",
                 static_cast<unsigned long long>(rec.corrupt));
  PointerSession session(set, pointer, joint, side);
  defs.push_back(pointer.carrier);  // labelled last
  FrameObserver observer(defs);
  std::vector<CarrierObservation> obs;
  for (const TrackerFrame& f : rec.frames) {
    observer.observe(f, &obs);
    session.update(static_cast<double>(f.host_time_ns) * 1e-9, obs);
  }
  Calibration cal;
  try {
    cal = session.finish();
  } catch (const CalibrationError&) {
    printSession(session, joint_side);
    throw;
  }
  printSession(session, joint_side);
  for (auto& m : cal.methods)
    if (m.source == "live") m.source = o.static_path;
  cal.sources = {{"pointer session", o.static_path, sha256File(o.static_path)},
                 {"pointer", o.pointer_path, sha256File(o.pointer_path)}};
  return cal;
}

int calibrateSession(const CalibrateOptions& o) {
  if (o.pointer_path.empty()) readTrial(o.static_path);  // refused, with the alternatives
  if (!o.functional.empty())
    throw UsageError(
        "--functional is for static trials: a pointer session's functional "
        "movement is the part recorded after the last landmark");
  if (o.joint.empty() || o.side.empty())
    throw UsageError("a pointer session needs --joint and --side (the joint it calibrates)");
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint || !side)
    throw UsageError("unknown --joint \"" + o.joint + "\" or --side \"" + o.side + "\"");
  const std::string joint_side =
      std::string(sideName(*side)) + " " + std::string(jointName(*joint));
  Calibration cal = replaySession(o, joint_side, *joint, *side);
  cal.software = "romscope " ROMSCOPE_VERSION_STRING;
  cal.created_utc = utcNowIso8601();
  printSegments(cal);
  writeCalibration(o.output, cal);
  std::printf("wrote %s\n", o.output.c_str());
  return kExitOk;
}

int calibrateCommand(const CalibrateOptions& o) {
  refuseInputs(o);
  if (isRecordingPath(o.static_path)) return calibrateSession(o);
  if (!o.pointer_path.empty() || !o.joint.empty() || !o.side.empty())
    throw UsageError("--pointer, --joint and --side are for a pointer session (SESSION.rsrec)");
  CalibrationInput in;
  std::vector<FunctionalTrial> trials;
  for (const auto& f : o.functional) trials.push_back(parseFunctional(f));
  if (!(o.still_tolerance_mm > 0)) throw UsageError("--still-mm must be positive");
  in.marker_set = loadMarkerSet(o.markerset_path);
  in.static_trial = readTrial(o.static_path, false, o.allow_truncated);
  in.static_source = o.static_path;
  Calibration cal;
  cal.sources.push_back({"static", o.static_path, sha256File(o.static_path)});
  for (auto& t : trials) {
    t.data = readTrial(t.source, true, o.allow_truncated);
    cal.sources.push_back(
        {"functional " + std::string(jointName(t.joint)) + "_" + std::string(sideName(t.side)),
         t.source, sha256File(t.source)});
    in.functional.push_back(std::move(t));
  }
  CalibrationOptions options;
  options.still_tolerance_mm = o.still_tolerance_mm;
  Calibration result = calibrate(in, options);
  result.sources = cal.sources;
  result.software = "romscope " ROMSCOPE_VERSION_STRING;
  result.created_utc = utcNowIso8601();
  printReport(result);
  writeCalibration(o.output, result);
  std::printf("wrote %s\n", o.output.c_str());
  return kExitOk;
}

}  // namespace

int runCalibrate(const CalibrateOptions& options) {
  try {
    return calibrateCommand(options);
  } catch (const CalibrationError& e) {  // the guard prints it: say that CAL.json was not written
    throw CalibrationError(std::string(e.what()) + "; nothing written");
  }
}

}  // namespace romscope::app
