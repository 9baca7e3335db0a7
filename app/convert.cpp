// romscope convert IN OUT: marker files by extension (.c3d <-> .trc), and a recording (.rsrec)
// labeled to carriers on export's path into either.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/batch_memory.h"
#include "app/commands.h"
#include "core/io/marker_file.h"
#include "core/io/output_file.h"

namespace romscope::app {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return ext;
}

std::size_t gapCount(const TrcData& d) {
  std::size_t gaps = 0;
  for (std::size_t f = 0; f < d.frameCount(); ++f)
    for (std::size_t m = 0; m < d.markerCount(); ++m) gaps += d.present(f, m) ? 0 : 1;
  return gaps;
}

// C3D frames are 1/rate apart and have no time of their own: say so when the times differ.
bool timesAreRegular(const TrcData& d) {
  if (d.frameCount() == 0) return true;
  const double period = 1.0 / d.data_rate_hz;
  for (std::size_t f = 0; f < d.frameCount(); ++f) {
    const double expected = d.times_s.front() + static_cast<double>(f) * period;
    if (std::fabs(d.times_s[f] - expected) > 0.5 * period) return false;
  }
  return true;
}

[[noreturn]] void usage(const std::string& message) {
  throw UsageError(message);
}

}  // namespace

int runConvert(const ConvertOptions& o) {
  keepFreedMemoryForReuse();
  const std::string in_ext = lowerExtension(o.input), out_ext = lowerExtension(o.output);
  if (!isMarkerFile(o.output))
    usage("OUT " + o.output + " must end in .trc or .c3d (it ends in '" + out_ext + "')");
  if (in_ext == ".rsrec") {
    if (o.carriers_path.empty())
      usage("a recording needs --markerset SET.json (or --carriers) to label its markers");
    ExportOptions ex;
    ex.recording = o.input;
    ex.trc = o.output;
    ex.carriers_path = o.carriers_path;
    ex.command = "convert";
    return runExport(ex);
  }
  if (!isMarkerFile(o.input))
    usage("IN " + o.input + " must end in .c3d, .trc or .rsrec (it ends in '" + in_ext + "')");
  if (!o.carriers_path.empty())
    usage("--markerset is for a recording (.rsrec); " + o.input + " is labeled already");
  refuseOverwritingInput(o.output, {{o.input, "the input IN"}});  // OutputRefused: exit 2
  const TrcData data = readMarkerFile(o.input, {o.allow_truncated});
  if (const std::string w = truncationWarning(data, o.input); !w.empty())
    std::fprintf(stderr, "romscope convert: warning: %s\n", w.c_str());
  if (out_ext == ".c3d" && !timesAreRegular(data)) {
    std::fprintf(stderr,
                 "romscope convert: warning: %s has irregular times; C3D keeps frames 1/%g s "
                 "apart, not the times\n",
                 o.input.c_str(), data.data_rate_hz);
  }
  writeMarkerFile(o.output, data);
  std::fprintf(stderr, "romscope convert: %zu frames, %zu markers (%zu gaps), %s → %s\n",
               data.frameCount(), data.markerCount(), gapCount(data), o.input.c_str(),
               o.output.c_str());
  return kExitOk;
}

}  // namespace romscope::app
