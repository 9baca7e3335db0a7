#pragma once
// CAL.json (docs/cli.md §2.8.3), versioned: the marker set, every segment's carrier
// layout, landmarks and anatomical frame in the carrier frame, the method and quality of every
// joint centre and axis, the gate, and the source files with their SHA-256.
#include <filesystem>
#include <string>
#include <string_view>

#include "core/calibration/calibration.h"

namespace romscope {

std::string formatCalibrationJson(const Calibration& calibration);
// Throws InputError naming the source: not JSON, not a romscope calibration, a newer version, a
// missing or malformed field (named), a rotation that is not orthonormal, a layout that does not
// define a carrier frame.
Calibration parseCalibrationJson(std::string_view text, const std::string& source);
Calibration loadCalibration(const std::filesystem::path& path);
// Writes through a temporary file and a rename, so a failed write leaves no partial file.
void writeCalibration(const std::filesystem::path& path, const Calibration& calibration);

}  // namespace romscope
