#pragma once
// Pointer (stylus) definitions as JSON: a carrier with a tip (docs/anatomical-frames.md §5).
//   {"name": "pointer", "markers_mm": [[x, y, z], …], "tip_mm": [x, y, z],
//    "pivot": {"rms_mm": 0.12, "max_mm": 0.4, "frames": 880, "rotation_deg": 41.0,
//              "created_utc": "…", "software": "romscope 0.1.0"}}
// markers_mm and tip_mm share the definition's coordinates (tracker frame = R·p + t for both).
// tip_mm is absent until `romscope pivot` has calibrated the pointer; "pivot" records that run.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "core/tracking/carrier.h"

namespace romscope {

struct PivotRecord {
  double rms_mm = 0, max_mm = 0, rotation_deg = 0;
  int frames = 0;
  std::string created_utc, software;
};

struct PointerDefinition {
  CarrierDefinition carrier;  // name ("pointer" when absent) and markers
  std::optional<Eigen::Vector3d> tip_mm;
  std::optional<PivotRecord> pivot;
};

// Throws InputError naming the source: not JSON (with its line), not an object, a name that is
// not a string, markers_mm missing or not 3–kMaxCarrierMarkers points of three finite numbers,
// the first three markers collinear, tip_mm not three finite numbers, a malformed "pivot".
PointerDefinition parsePointerJson(std::string_view text, const std::string& source);
PointerDefinition loadPointer(const std::filesystem::path& path);
std::string formatPointerJson(const PointerDefinition& pointer);
// Writes through a temporary file and a rename, so a failed write leaves no partial file.
void writePointer(const std::filesystem::path& path, const PointerDefinition& pointer);

}  // namespace romscope
