// romscope record: raw tracker frames into a recording; romscope export: a recording labeled to
// carriers and written as TRC.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/session/device_source.h"
#include "core/acquisition/recording_source.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/marker_file.h"
#include "core/io/marker_set.h"
#include "core/io/output_file.h"
#include "core/io/recording.h"
#include "core/io/trc.h"
#include "core/measure/frame_observer.h"
#include "core/ndi/rom_file.h"
#include "core/tracking/labeling.h"

namespace romscope::app {
namespace {

volatile std::sig_atomic_t g_record_stop = 0;
extern "C" void onRecordSignal(int) {
  g_record_stop = 1;
}

}  // namespace

int runRecord(const RecordOptions& o) {
  try {
    if (o.seconds <= 0) {
      std::fprintf(stderr, "romscope record: --seconds must be positive\n");
      return kExitUsage;
    }
    // refused before the device is touched: a recording is never written over by accident
    refuseOverwritingInput(o.output, {{o.device, "the --device recording"}});
    refuseExistingRecording(o.output, o.overwrite);
    DeviceSpec spec;
    spec.device = o.device;
    spec.tool_roms = splitList(o.tools);
    spec.seed = o.seed;
    DeviceSource device = openDevice(spec);
    // created once the source is connected: the header names the device as VER did, its firmware
    // and the rate set on it (recordingHeaderFor, as measure does)
    std::unique_ptr<RecordingWriter> writer;
    AcquisitionThread acquisition(device.factory);
    g_record_stop = 0;
    auto old_int = std::signal(SIGINT, onRecordSignal);
    auto old_term = std::signal(SIGTERM, onRecordSignal);
    acquisition.start();
    std::int64_t t0 = -1;
    bool done = false;
    int code = kExitOk;
    while (!done) {
      AcquisitionEvent e;
      while (acquisition.pollEvent(&e)) {
        std::fprintf(stderr, "romscope record: %s\n", e.text.c_str());
        if (e.kind == AcquisitionEvent::Kind::Connected && !writer)
          writer = std::make_unique<RecordingWriter>(
              o.output, recordingHeaderFor(device.description, e.identity), o.overwrite);
        if (e.kind == AcquisitionEvent::Kind::Error && t0 < 0) {
          code = kExitData;
          done = true;
        }
      }
      TrackerFrame f;
      while (acquisition.tryPop(&f)) {
        if (t0 < 0) t0 = f.host_time_ns;
        if (static_cast<double>(f.host_time_ns - t0) * 1e-9 > o.seconds) {
          done = true;
          break;
        }
        if (!writer)  // not expected: Connected comes before the first frame
          writer = std::make_unique<RecordingWriter>(
              o.output, recordingHeaderFor(device.description, SourceIdentity{}), o.overwrite);
        writer->append(f);
      }
      if (g_record_stop) done = true;
      if (device.replay && acquisition.state() == AcquisitionState::Finished &&
          acquisition.queued() == 0)
        done = true;
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    acquisition.stop();
    if (writer) writer->close();  // in place now (a replaced recording only now)
    const std::uint64_t recorded = writer ? writer->frames() : 0;
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    const AcquisitionCounters c = acquisition.counters();
    std::fprintf(
        stderr,
        "romscope record: %llu frames in %s (%llu dropped, %llu CRC errors, %llu reconnects)\n",
        static_cast<unsigned long long>(recorded), o.output.c_str(),
        static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.crc_errors),
        static_cast<unsigned long long>(c.reconnects));
    if (code == kExitOk && recorded == 0) {
      std::fprintf(stderr, "romscope record: no frame was received from %s\n",
                   device.description.c_str());
      return kExitData;
    }
    return code;
  } catch (const OutputRefused& e) {
    std::fprintf(stderr, "romscope record: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope record: %s\n", e.what());
    return kExitData;
  }
}

int runExport(const ExportOptions& o) {
  if (!isMarkerFile(o.trc)) {
    std::fprintf(stderr, "romscope %s: %s must end in .trc or .c3d (it ends in '%s')\n",
                 o.command.c_str(), o.trc.c_str(),
                 std::filesystem::path(o.trc).extension().string().c_str());
    return kExitUsage;
  }
  try {
    refuseOverwritingInput(o.trc,
                           {{o.recording, "the recording"}, {o.carriers_path, "--carriers"}});
  } catch (const OutputRefused& e) {
    std::fprintf(stderr, "romscope %s: %s\n", o.command.c_str(), e.what());
    return kExitUsage;
  }
  try {
    const Recording rec = readRecording(o.recording);
    // a marker set's labels name the TRC columns (default NAME_1, NAME_2, …)
    const MarkerSet set = loadMarkerSet(o.carriers_path);
    const auto defs = loadCarriersJson(o.carriers_path);
    if (defs.empty()) throw InputError(o.carriers_path, "defines no carriers");
    FrameObserver observer(defs);
    TrcData trc;
    trc.data_rate_hz = trc.camera_rate_hz = rec.header.rate_hz > 0 ? rec.header.rate_hz : 60;
    std::size_t markers = 0;
    for (const auto& c : set.carriers) {
      for (std::size_t i = 0; i < c.def.markers_mm.size(); ++i) trc.labels.push_back(c.label(i));
      markers += c.def.markers_mm.size();
    }
    std::vector<CarrierObservation> obs;
    const std::int64_t t0 = rec.frames.empty() ? 0 : rec.frames.front().host_time_ns;
    double last_t = -1;
    for (const TrackerFrame& f : rec.frames) {
      double t = static_cast<double>(f.host_time_ns - t0) * 1e-9;
      if (t <= last_t) t = last_t + 1e-6;  // TRC times must increase
      last_t = t;
      observer.observe(f, &obs);
      trc.frame_numbers.push_back(f.device_frame);
      trc.times_s.push_back(t);
      for (std::size_t c = 0; c < defs.size(); ++c)
        for (std::size_t i = 0; i < defs[c].markers_mm.size(); ++i)
          for (int k = 0; k < 3; ++k)
            trc.coords_mm.push_back(obs[c].visible[i] ? obs[c].position_mm[i][k] : std::nan(""));
    }
    writeMarkerFile(o.trc, trc);  // .trc or .c3d
    std::fprintf(stderr, "romscope %s: %zu frames, %zu markers of %zu carriers → %s%s\n",
                 o.command.c_str(), trc.frameCount(), markers, defs.size(), o.trc.c_str(),
                 rec.truncated ? " (the recording was truncated; every complete frame is in)" : "");
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope %s: %s\n", o.command.c_str(), e.what());
    return kExitData;
  }
}

int runMakeRom(const MakeRomOptions& o) {
  try {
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
  } catch (const OutputRefused& e) {
    std::fprintf(stderr, "romscope make-rom: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope make-rom: %s\n", e.what());
    return kExitData;
  }
}

}  // namespace romscope::app
