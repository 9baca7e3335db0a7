// TRC writer: the format trc_read.cpp reads, in mm, six decimals per coordinate; the rows are
// formatted in chunks on every core and joined in order.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/io/fixed_text.h"
#include "core/io/input_error.h"
#include "core/io/mapped_file.h"
#include "core/io/output_file.h"
#include "core/io/parallel.h"
#include "core/io/trc.h"

namespace romscope {

namespace {

void appendShortest(std::string& out, double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc()) out.append(buf, ptr);
}

void appendInt(std::string& out, long v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc()) out.append(buf, ptr);
}

// Frames [begin, end) as TRC rows: Frame#, Time, then X/Y/Z in mm (empty cells for a gap). Each
// row is written into one buffer with room for its longest form, then appended whole.
void appendRows(std::string& out, const TrcData& data, std::size_t begin, std::size_t end) {
  const std::size_t markers = data.markerCount();
  std::vector<char> row(64 + kMaxFixedChars + markers * 3 * (kMaxFixedChars + 1));
  for (std::size_t f = begin; f < end; ++f) {
    char* p = row.data();
    const long frame =
        f < data.frame_numbers.size() ? data.frame_numbers[f] : static_cast<long>(f + 1);
    p = std::to_chars(p, p + 24, frame).ptr;
    *p++ = '\t';
    p = std::to_chars(p, p + kMaxFixedChars, data.times_s[f]).ptr;  // shortest exact form
    for (std::size_t m = 0; m < markers; ++m) {
      const double* xyz = data.marker(f, m);
      if (std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2])) {
        for (int a = 0; a < 3; ++a) *p++ = '\t';
        continue;
      }
      for (int a = 0; a < 3; ++a) {
        *p++ = '\t';
        p = writeFixed(p, xyz[a], 6);
      }
    }
    *p++ = '\n';
    out.append(row.data(), p);
  }
}

// The header, then the rows in chunks formatted on every core, in file order.
std::vector<std::string> formatTrcPieces(const TrcData& data, const std::string& file_name) {
  const std::size_t frames = data.frameCount();
  const std::size_t markers = data.markerCount();
  std::string out;
  out.reserve(256 + markers * 16);

  out += "PathFileType\t4\t(X/Y/Z)\t";
  out += file_name;
  out += '\n';
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  appendShortest(out, data.data_rate_hz);
  out += '\t';
  appendShortest(out, data.camera_rate_hz);
  out += '\t';
  appendInt(out, static_cast<long>(frames));
  out += '\t';
  appendInt(out, static_cast<long>(markers));
  out += "\tmm\t";
  appendShortest(out, data.data_rate_hz);
  out += '\t';
  appendInt(out, data.frame_numbers.empty() ? 1 : data.frame_numbers.front());
  out += '\t';
  appendInt(out, static_cast<long>(frames));
  out += '\n';

  out += "Frame#\tTime";
  for (const std::string& label : data.labels) {
    out += '\t';
    out += label;
    out += "\t\t";
  }
  out += '\n';
  out += "\t";
  for (std::size_t m = 1; m <= markers; ++m) {
    const std::string n = std::to_string(m);
    out += "\tX" + n + "\tY" + n + "\tZ" + n;
  }
  out += "\n\n";

  // the rows in chunks on every core
  const std::size_t chunks = std::min<std::size_t>(workerThreads(), frames / 1024 + 1);
  std::vector<std::string> pieces(chunks + 1);
  pieces[0] = std::move(out);
  runInParallel(chunks, [&](std::size_t k) {
    const std::size_t begin = frames * k / chunks, end = frames * (k + 1) / chunks;
    reserveHugePages(pieces[k + 1], (end - begin) * (24 + markers * 3 * 12));
    appendRows(pieces[k + 1], data, begin, end);
  });
  return pieces;
}

}  // namespace

std::string formatTrc(const TrcData& data, const std::string& file_name) {
  std::vector<std::string> pieces = formatTrcPieces(data, file_name);
  std::size_t size = 0;
  for (const std::string& p : pieces) size += p.size();
  std::string out = std::move(pieces[0]);
  out.reserve(size);
  for (std::size_t k = 1; k < pieces.size(); ++k) out += pieces[k];
  return out;
}

void writeTrc(const std::filesystem::path& path, const TrcData& data) {
  const std::vector<std::string> pieces = formatTrcPieces(data, path.filename().string());
  AtomicOutputFile file(path);
  for (const std::string& p : pieces) file.write(p);
  file.commit();
}

}  // namespace romscope
