// libFuzzer target: arbitrary text through the calibration (CAL.json) and pointer-definition
// readers (core/calibration/calibration_file.cpp, pointer_file.cpp).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either parses or throws InputError naming the source;
// - what parses keeps the documented limits (a supported version, 3–8 markers with one label
//   each, a carrier frame, orthonormal rotations) and writes and reads back to the same content.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/calibration/calibration_file.h"
#include "core/calibration/pointer_file.h"
#include "core/io/input_error.h"

using namespace romscope;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool rejects(const InputError& e, std::string_view source) {
  const std::string_view what = e.what();
  return what.substr(0, source.size()) == source && what.size() > source.size() &&
         (what[source.size()] == ':' || what[source.size()] == ' ');
}

bool sameFrame(const RigidFrame& a, const RigidFrame& b) {
  return a.R == b.R && a.o_mm == b.o_mm;
}

void fuzzCalibration(std::string_view text) {
  Calibration c;
  try {
    c = parseCalibrationJson(text, "fuzz.json");
  } catch (const InputError& e) {
    check(rejects(e, "fuzz.json"));
    return;
  }
  check(c.version >= 1 && c.version <= kCalibrationVersion);
  check(!c.segments.empty());
  for (const SegmentCalibration& s : c.segments) {
    check(s.layout.markers_mm.size() >= 3 && s.layout.markers_mm.size() <= kMaxCarrierMarkers);
    check(s.labels.size() == s.layout.markers_mm.size());
    check(carrierFrame(s.layout.markers_mm).has_value());
    check(s.side.has_value() == segmentIsBilateral(s.segment));
    check(std::isfinite(s.misalignment_deg));
  }

  const Calibration back = parseCalibrationJson(formatCalibrationJson(c), "back.json");
  check(back.version == c.version && back.software == c.software);
  check(back.created_utc == c.created_utc);
  check(back.marker_set.carriers.size() == c.marker_set.carriers.size());
  check(back.marker_set.landmarks == c.marker_set.landmarks);
  check(back.sources.size() == c.sources.size() && back.methods.size() == c.methods.size());
  check(back.static_seconds == c.static_seconds && back.gate_distance_mm == c.gate_distance_mm);
  check(back.segments.size() == c.segments.size());
  for (std::size_t i = 0; i < c.segments.size(); ++i) {
    const SegmentCalibration& a = c.segments[i];
    const SegmentCalibration& b = back.segments[i];
    check(a.segment == b.segment && a.side == b.side && a.carrier == b.carrier);
    check(a.labels == b.labels && a.layout.markers_mm == b.layout.markers_mm);
    check(sameFrame(a.anatomical, b.anatomical) && sameFrame(a.static_pose, b.static_pose));
    check(a.landmarks.size() == b.landmarks.size());
  }
}

void fuzzPointer(std::string_view text) {
  PointerDefinition p;
  try {
    p = parsePointerJson(text, "fuzz.json");
  } catch (const InputError& e) {
    check(rejects(e, "fuzz.json"));
    return;
  }
  check(!p.carrier.name.empty());
  check(p.carrier.markers_mm.size() >= 3 && p.carrier.markers_mm.size() <= kMaxCarrierMarkers);
  check(carrierFrame(p.carrier.markers_mm).has_value());
  check(!p.tip_mm || p.tip_mm->allFinite());

  const PointerDefinition back = parsePointerJson(formatPointerJson(p), "back.json");
  check(back.carrier.name == p.carrier.name);
  check(back.carrier.markers_mm == p.carrier.markers_mm);
  check(back.tip_mm == p.tip_mm);
  check(back.pivot.has_value() == p.pivot.has_value());
  if (p.pivot) {
    check(back.pivot->frames == p.pivot->frames && back.pivot->rms_mm == p.pivot->rms_mm);
    check(back.pivot->created_utc == p.pivot->created_utc);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzzCalibration(text);
  fuzzPointer(text);
  return 0;
}
