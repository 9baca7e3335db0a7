#pragma once
// TRC marker files (OpenSim's format): tab separated, five header lines, then
// "Frame#<TAB>Time<TAB>X1<TAB>Y1<TAB>Z1…" rows; empty cells, NaN and a sample of exactly
// 0 0 0 (what converters that ignore the C3D residual write) mark a missing sample.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace romscope {

struct TrcData {
  double data_rate_hz = 60.0;
  double camera_rate_hz = 60.0;
  std::string units = "mm";         // units named in the file header; coordinates are mm
  std::vector<std::string> labels;  // one per marker
  std::vector<long> frame_numbers;  // one per frame
  std::vector<double> times_s;      // one per frame
  std::vector<double> coords_mm;    // frame-major: [frame][marker][xyz]; NaN where missing
  std::size_t zero_gaps = 0;        // samples written as exactly 0 0 0, read as gaps
  // the header's frame count where a truncated file was read (allow_truncated), else 0
  std::size_t header_frames = 0;

  std::size_t frameCount() const { return times_s.size(); }
  std::size_t markerCount() const { return labels.size(); }
  const double* marker(std::size_t frame, std::size_t m) const {
    return coords_mm.data() + (frame * labels.size() + m) * 3;
  }
  bool present(std::size_t frame, std::size_t m) const { return !std::isnan(marker(frame, m)[0]); }
  std::optional<std::size_t> findLabel(std::string_view label) const;
};

// A file that holds fewer frames than its header says is refused with both counts ("is
// truncated: the header says 960 frames, the file holds 460"), or, with allow_truncated, read up
// to its last whole frame with TrcData::header_frames set (the caller warns).
struct MarkerReadOptions {
  bool allow_truncated = false;
  unsigned threads = 0;  // TRC rows are parsed on this many threads; 0: one per core
};

// Parse TRC text; source names the file in error messages. Throws InputError naming the source
// and the 1-based line for: empty or truncated input, a header that is not TRC, unknown units,
// non-numeric or non-finite or out-of-range cells (|x| > 1e6 mm), rows of the wrong width, a
// marker with only some of X/Y/Z, fewer rows than the header's NumFrames.
TrcData parseTrc(std::string_view text, const std::string& source,
                 const MarkerReadOptions& options = {});
// throws InputError (also if unreadable)
TrcData readTrc(const std::filesystem::path& path, const MarkerReadOptions& options = {});
// "is truncated: the header says H frames, the file holds N" (the readers' message)
std::string truncationMessage(std::size_t header_frames, std::size_t held);
// For data read with allow_truncated: "SOURCE: is truncated: …; read the N frames it holds",
// empty when the file was whole.
std::string truncationWarning(const TrcData& data, const std::string& source);

// Write TRC in mm with the given labels; missing samples as empty cells.
std::string formatTrc(const TrcData& data, const std::string& file_name);
void writeTrc(const std::filesystem::path& path, const TrcData& data);

}  // namespace romscope
