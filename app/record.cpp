// romscope record: raw tracker frames into a recording; romscope export: a recording labeled to
// carriers and written as TRC.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/angle_choice.h"
#include "app/batch_memory.h"
#include "app/commands.h"
#include "app/session/live_session.h"
#include "core/acquisition/recording_source.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"
#include "core/io/marker_set.h"
#include "core/io/output_file.h"
#include "core/io/recording.h"
#include "core/io/trc.h"
#include "core/measure/recorded_markers.h"
#include "core/ndi/rom_file.h"
#include "core/tracking/labeling.h"

namespace romscope::app {
namespace {

// Every frame of the session into the recording, until --seconds, the end of a replay, Ctrl-C
// or SIGTERM; the session closes the file before it returns.
int record(const RecordOptions& o) {
  if (o.seconds <= 0) throw UsageError("--seconds must be positive");
  // refused before the device is touched: a recording is never written over by accident
  refuseOverwritingInput(o.output, {{o.device, "the --device recording"}});
  refuseExistingRecording(o.output, o.overwrite);
  DeviceSpec spec;
  spec.device = o.device;
  spec.tool_roms = splitList(o.tools);
  spec.seed = o.seed;
  LiveSessionOptions options;
  options.seconds = o.seconds;
  // its header names the device as VER did, its firmware and the rate set on it (as measure's)
  options.record_path = o.output;
  options.overwrite = o.overwrite;
  LiveSession session(openDevice(spec), options);
  LiveSessionHooks hooks;
  hooks.event = [](const AcquisitionEvent& e) {
    std::fprintf(stderr, "romscope record: %s\n", e.text.c_str());
  };
  const StopReason reason = session.run(hooks);
  const AcquisitionCounters c = session.acquisition().counters();
  // the frames the session handed on beside those in the file: a recording that lost any says so
  std::fprintf(stderr,
               "romscope record: %llu frames in %s of %llu delivered (%llu dropped, %llu CRC "
               "errors, %llu reconnects)\n",
               static_cast<unsigned long long>(session.recordedFrames()), o.output.c_str(),
               static_cast<unsigned long long>(session.framesDelivered()),
               static_cast<unsigned long long>(c.dropped),
               static_cast<unsigned long long>(c.crc_errors),
               static_cast<unsigned long long>(c.reconnects));
  if (reason != StopReason::NoDevice && session.recordedFrames() == 0) {
    std::fprintf(stderr, "romscope record: no frame was received from %s\n",
                 session.description().c_str());
    return kExitData;
  }
  return reason == StopReason::NoDevice ? kExitData : kExitOk;
}

}  // namespace

// Errors end the command in the one guard main() runs every command through (runGuarded:
// a usage error 2, any other failure 1); the command itself does not catch them.
int runRecord(const RecordOptions& o) {
  return record(o);
}

// export, and convert of a recording (o.command names which for the summary line). Errors go to
// the guard: a wrong extension or an output that is an input is a usage error (2); a recording
// or carrier file that cannot be read, or an output that cannot be written, is 1.
int runExport(const ExportOptions& o) {
  keepFreedMemoryForReuse();
  if (!isMarkerFile(o.trc))
    throw UsageError(o.trc + " must end in .trc or .c3d (it ends in '" +
                     std::filesystem::path(o.trc).extension().string() + "')");
  refuseOverwritingInput(o.trc, {{o.recording, "the recording"}, {o.carriers_path, "--carriers"}});
  (void)readRecordingHeader(o.recording);  // a file that is no recording is named first
  // a marker set's labels name the TRC columns (default NAME_1, NAME_2, …)
  const MarkerSet set = loadMarkerSet(o.carriers_path);
  const auto defs = loadCarriersJson(o.carriers_path);
  if (defs.empty()) throw InputError(o.carriers_path, "defines no carriers");
  // read frame by frame, labeled in file order (core/measure/recorded_markers.h)
  const RecordedMarkers rec = labelRecording(o.recording, set, defs);
  writeMarkerFile(o.trc, rec.trc);  // .trc or .c3d
  std::fprintf(
      stderr, "romscope %s: %zu frames, %zu markers of %zu carriers → %s%s\n", o.command.c_str(),
      rec.trc.frameCount(), rec.trc.markerCount(), defs.size(), o.trc.c_str(),
      rec.scan.truncated ? " (the recording was truncated; every complete frame is in)" : "");
  return kExitOk;
}

// Errors go to the guard: no such carrier is an input error (1), an output that is --carriers a
// usage error (2).
int runMakeRom(const MakeRomOptions& o) {
  const auto defs = loadCarriersJson(o.carriers_path);
  for (const auto& d : defs) {
    if (d.name != o.carrier) continue;
    for (const auto& w : checkCarrierDefinition(d))
      std::fprintf(stderr, "romscope make-rom: warning: %s\n", w.c_str());
    const auto rom = ndi::makeRom(d, "romscope-" + d.name);
    refuseOverwritingInput(o.output, {{o.carriers_path, "--carriers"}});
    writeFileAtomically(o.output,
                        std::string_view(reinterpret_cast<const char*>(rom.data()), rom.size()));
    std::fprintf(stderr, "romscope make-rom: carrier \"%s\" (%zu markers) → %s\n", d.name.c_str(),
                 d.markers_mm.size(), o.output.c_str());
    return kExitOk;
  }
  throw InputError(o.carriers_path, "no carrier named \"" + o.carrier + "\"");
}

}  // namespace romscope::app
