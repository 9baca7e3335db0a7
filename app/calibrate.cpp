// romscope calibrate: the anatomical calibration (CAST) of a marker set from a static trial and
// functional trials, written as CAL.json (core/calibration).
#include <cstdio>
#include <ctime>
#include <string>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/calibration/calibration.h"
#include "core/calibration/calibration_error.h"
#include "core/calibration/calibration_file.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"
#include "core/io/marker_set.h"
#include "core/io/sha256.h"
#include "core/io/trc.h"
#include "core/io/utc_time.h"

namespace romscope::app {
namespace {

// Static and functional trials are TRC or C3D files (a recording is converted first).
TrcData readTrial(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".rsrec")
    throw InputError(path,
                     "calibration trials are TRC or C3D files: convert it first (romscope "
                     "convert FILE.rsrec OUT.trc --markerset SET.json)");
  return readMarkerFile(path);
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

void printReport(const Calibration& cal) {
  std::printf(
      "static trial: %.2f s still, carrier fit residual %.3f mm RMS; gate %.2f mm "
      "residual, %.2f mm distance\n",
      cal.static_seconds, cal.static_residual_mm, cal.gate_residual_mm, cal.gate_distance_mm);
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

int calibrateCommand(const CalibrateOptions& o) {
  CalibrationInput in;
  std::vector<FunctionalTrial> trials;
  for (const auto& f : o.functional) trials.push_back(parseFunctional(f));
  if (!(o.still_tolerance_mm > 0)) throw UsageError("--still-mm must be positive");
  in.marker_set = loadMarkerSet(o.markerset_path);
  in.static_trial = readTrial(o.static_path);
  in.static_source = o.static_path;
  Calibration cal;
  cal.sources.push_back({"static", o.static_path, sha256File(o.static_path)});
  for (auto& t : trials) {
    t.data = readTrial(t.source);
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
  } catch (const UsageError& e) {
    std::fprintf(stderr, "romscope calibrate: %s\n", e.what());
    return kExitUsage;
  } catch (const InputError& e) {
    std::fprintf(stderr, "romscope calibrate: %s\n", e.what());
    return kExitData;
  } catch (const CalibrationError& e) {
    std::fprintf(stderr, "romscope calibrate: %s; nothing written\n", e.what());
    return kExitData;
  }
}

}  // namespace romscope::app
