// romscope pivot: pivot calibration of a pointer (stylus), docs/anatomical-frames.md §5.1. The
// pointer's tip rests in a divot while it is rotated about two axes; each tracked frame gives the
// pointer's pose (its markers labeled from the strays by its layout, as measure does, or a tool
// the Polaris tracks from --tool FILE.rom); solvePivot finds the tip in the pointer's definition
// coordinates and the divot. Prints the RMS (the QC figure), the largest residual, the frames and
// the rotation, and writes the pointer JSON with tip_mm and a "pivot" record.
#include "core/calibration/pivot.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "app/session/live_session.h"
#include "core/acquisition/acquisition.h"
#include "core/calibration/calibration_error.h"
#include "core/calibration/pointer_file.h"
#include "core/geometry/rigid_fit.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/io/utc_time.h"
#include "core/measure/frame_observer.h"
#include "core/ndi/rom_file.h"

namespace romscope::app {
namespace {

constexpr double kMaxFitRmsMm = 1.0;  // a frame whose markers fit the layout worse is dropped

struct Collected {
  std::vector<PoseSample> poses;
  long frames = 0, unseen = 0, poor_fit = 0;
  bool tracked = false;
};

// One frame's pointer pose, when at least 3 of its markers are seen and fit its layout.
void takePose(const PointerDefinition& pointer, const CarrierObservation& seen, Collected* c) {
  std::vector<Eigen::Vector3d> model, measured;
  for (int i = 0; i < seen.count; ++i)
    if (seen.visible[static_cast<std::size_t>(i)]) {
      model.push_back(pointer.carrier.markers_mm[static_cast<std::size_t>(i)]);
      measured.push_back(seen.position_mm[static_cast<std::size_t>(i)]);
    }
  if (model.size() < 3) {
    ++c->unseen;
    return;
  }
  const RigidFit fit = fitRigidClosedForm(model, measured, {}, false);
  if (!fit.ok || fit.rms_mm > kMaxFitRmsMm) {
    ++c->poor_fit;
    return;
  }
  c->poses.push_back({fit.R, fit.t});  // definition coordinates → tracker
}

DeviceSpec pivotDevice(const PivotOptions& o, const PointerDefinition& pointer) {
  DeviceSpec spec;
  spec.device = o.device;
  if (!o.tool.empty()) spec.tool_roms = {o.tool};
  spec.seed = o.seed;
  spec.noise_mm = o.noise_mm;
  spec.replay_speed = o.replay_speed;
  // the emulator's examiner holds this pointer; its true tip is the file's tip_mm, else the
  // definition's origin
  spec.sim_pointer = pointer.carrier;
  spec.sim_pointer_tip_mm = pointer.tip_mm.value_or(Eigen::Vector3d::Zero());
  return spec;
}

// The pointer's poses over the session: until --seconds, the end of a replay, Ctrl-C or SIGTERM
// (what came until then is solved).
Collected collect(const PivotOptions& o, const PointerDefinition& pointer) {
  LiveSessionOptions options;
  options.seconds = o.seconds;
  options.observed = {pointer.carrier};
  options.tool_of = {-1};
  if (!o.tool.empty()) {
    const CarrierDefinition rom = ndi::loadRom(o.tool);
    if (rom.markers_mm.size() != pointer.carrier.markers_mm.size())
      throw InputError(o.tool, "has " + std::to_string(rom.markers_mm.size()) +
                                   " markers but the pointer has " +
                                   std::to_string(pointer.carrier.markers_mm.size()));
    options.tool_of = {0};
  }
  LiveSession session(openDevice(pivotDevice(o, pointer)), options);
  std::fprintf(stderr,
               "romscope pivot: connecting to %s; keep the tip in the divot and rotate "
               "the pointer about two axes\n",
               session.description().c_str());
  Collected c;
  std::vector<CarrierObservation> obs;
  LiveSessionHooks hooks;
  hooks.event = [](const AcquisitionEvent& e) {
    std::fprintf(stderr, "romscope pivot: %s\n", e.text.c_str());
  };
  hooks.frame = [&](const TrackerFrame& f) {
    ++c.frames;
    session.observer()->observe(f, &obs);
    takePose(pointer, obs[0], &c);
  };
  session.run(hooks);
  c.tracked = session.tracked();
  if (!c.tracked) throw InputError(o.device, "no frame was received");
  return c;
}

int pivot(const PivotOptions& o) {
  if (!(o.seconds > 0)) throw UsageError("--seconds must be positive");
  // --output may be --pointer itself (the tip is added to it, atomically); never the recording
  try {
    refuseOverwritingInput(o.output, {{o.device, "the --device recording"}, {o.tool, "--tool"}});
  } catch (const OutputRefused& e) {
    throw UsageError(e.what());
  }
  PointerDefinition pointer = loadPointer(o.pointer_path);
  const Collected c = collect(o, pointer);
  std::fprintf(stderr,
               "romscope pivot: %ld frames, %zu with the pointer (%ld without 3 of its markers, "
               "%ld fitting its layout worse than %.1f mm)\n",
               c.frames, c.poses.size(), c.unseen, c.poor_fit, kMaxFitRmsMm);
  const PivotResult r = [&] {
    try {
      return solvePivot(c.poses);
    } catch (const CalibrationError& e) {  // the data cannot determine a tip: say it is refused
      throw CalibrationError(std::string("refused: ") + e.what());
    }
  }();
  std::printf("pivot RMS %.3f mm, max %.3f mm, %d frames (%d rejected), rotation %.1f°\n", r.rms_mm,
              r.max_mm, r.frames, r.rejected, r.rotation_deg);
  std::printf(
      "tip [%.3f, %.3f, %.3f] mm in the pointer's coordinates, %.1f mm from its first "
      "marker; divot [%.2f, %.2f, %.2f] mm\n",
      r.tip_mm.x(), r.tip_mm.y(), r.tip_mm.z(), (r.tip_mm - pointer.carrier.markers_mm[0]).norm(),
      r.pivot_mm.x(), r.pivot_mm.y(), r.pivot_mm.z());
  if (pointer.tip_mm)
    std::printf("previous tip_mm was %.3f mm away\n", (*pointer.tip_mm - r.tip_mm).norm());
  pointer.tip_mm = r.tip_mm;
  pointer.pivot =
      PivotRecord{r.rms_mm, r.max_mm,        r.rotation_deg,
                  r.frames, utcNowIso8601(), std::string("romscope ") + ROMSCOPE_VERSION_STRING};
  writePointer(o.output, pointer);
  std::fprintf(stderr, "romscope pivot: wrote %s\n", o.output.c_str());
  return kExitOk;
}

}  // namespace

// Errors end the command in the one guard main() runs every command through (runGuarded:
// a usage error 2, any other failure 1); the command itself does not catch them.
int runPivot(const PivotOptions& options) {
  return pivot(options);
}

}  // namespace romscope::app
