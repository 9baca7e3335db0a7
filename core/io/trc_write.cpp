// TRC writer: the format trc_read.cpp reads, in mm, six decimals per coordinate.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/io/trc.h"

namespace romscope {

namespace {

void appendShortest(std::string& out, double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc()) out.append(buf, ptr);
}

void appendFixed6(std::string& out, double v) {
  char buf[400];  // fixed notation of any double fits
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  if (ec == std::errc()) out.append(buf, ptr);
}

void appendInt(std::string& out, long v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc()) out.append(buf, ptr);
}

}  // namespace

std::string formatTrc(const TrcData& data, const std::string& file_name) {
  const std::size_t frames = data.frameCount();
  const std::size_t markers = data.markerCount();
  std::string out;
  out.reserve(256 + markers * 16 + frames * (24 + markers * 3 * 12));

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

  for (std::size_t f = 0; f < frames; ++f) {
    appendInt(out,
              f < data.frame_numbers.size() ? data.frame_numbers[f] : static_cast<long>(f + 1));
    out += '\t';
    appendShortest(out, data.times_s[f]);
    for (std::size_t m = 0; m < markers; ++m) {
      const double* p = data.marker(f, m);
      if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) {
        out += "\t\t\t";
        continue;
      }
      for (int a = 0; a < 3; ++a) {
        out += '\t';
        appendFixed6(out, p[a]);
      }
    }
    out += '\n';
  }
  return out;
}

void writeTrc(const std::filesystem::path& path, const TrcData& data) {
  writeFileAtomically(path, formatTrc(data, path.filename().string()));
}

}  // namespace romscope
