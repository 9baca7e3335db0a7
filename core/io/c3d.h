#pragma once
// C3D marker files (https://www.c3d.org; docs/c3d.md), read into and written from
// the same TrcData that TRC files give, so every consumer takes either file.
//
// Read: Intel, DEC and SGI/MIPS processor formats; int16 data (POINT:SCALE > 0, values × SCALE)
// and float data (SCALE < 0); labels from POINT:LABELS, LABELS2, LABELS3, …; the frame count from
// POINT:FRAMES, or past 65535 from POINT:LONG_FRAMES or TRIAL:ACTUAL_START/END_FIELD; a file
// whose data end before that count is refused, or read to its last whole frame with
// allow_truncated (MarkerReadOptions, trc.h); POINT:UNITS m/cm/mm converted to mm; analog data
// skipped. A point with a negative residual (word 4) is a gap (NaN), and so is one at exactly 0 0 0
// (counted in zero_gaps, as the TRC reader counts them). Frame numbers start at the file's first
// frame and times at 0 s, one frame per 1/POINT:RATE.
//
// Write: Intel float data with POINT:USED/SCALE/RATE/FRAMES/DATA_START/LABELS(2…)/DESCRIPTIONS/
// UNITS ("mm"), ANALOG:USED 0, MANUFACTURER:SOFTWARE "romscope", and for more than 65535 frames
// POINT:LONG_FRAMES and TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD. Gaps get residual −1. A C3D
// frame has no time of its own: frames are data_rate_hz apart.
#include <filesystem>
#include <string>
#include <string_view>

#include "core/io/trc.h"

namespace romscope {

// Parses C3D bytes; source names the file in errors. Throws InputError naming the source and
// what is wrong: a truncated header, a parameter section or data start past the end, parameter
// offsets that go back, bad element sizes, a frame rate that is not positive, unknown units,
// a coordinate beyond 1e6 mm. Never allocates more than the bytes can hold.
TrcData parseC3d(std::string_view bytes, const std::string& source,
                 const MarkerReadOptions& options = {});
// throws InputError (also if unreadable)
TrcData readC3d(const std::filesystem::path& path, const MarkerReadOptions& options = {});

// The file's bytes. Throws InputError naming file_name for more than 65535 markers, a label
// longer than 255 bytes, or a rate that is not positive.
std::string formatC3d(const TrcData& data, const std::string& file_name);
void writeC3d(const std::filesystem::path& path, const TrcData& data);

}  // namespace romscope
