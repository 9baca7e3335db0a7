// TRC reader: the file mapped, not copied (mapped_file.h); the header here, then the rows in
// parallel chunks with std::from_chars, no allocation per row or cell (trc_rows.h;
// docs/architecture.md §5.6).
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>

#include "core/io/input_error.h"
#include "core/io/mapped_file.h"
#include "core/io/trc.h"
#include "core/io/trc_rows.h"
#include "core/io/trc_text.h"

namespace romscope {

namespace {

using namespace trc_text;

constexpr long kMaxMarkers = 100000;

// Splits a header line on tabs (header lines are few; allocation here is fine).
std::vector<std::string_view> splitTabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, tab - start));
    start = tab + 1;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// Millimetres per unit, or 0 for an unknown unit.
double unitScaleToMm(std::string_view units) {
  const std::string u = lower(trim(units));
  if (u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" ||
      u == "millimetres") {
    return 1.0;
  }
  if (u == "cm" || u == "centimeter" || u == "centimeters" || u == "centimetre" ||
      u == "centimetres") {
    return 10.0;
  }
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1000.0;
  return 0.0;
}

// OpenSim writes and reads header fields separated by one or more tabs: when the lines pair up
// only without their empty fields, pair them that way; otherwise by position, so that a value
// left empty under its key is still reported as missing.
void alignHeaderFields(std::vector<std::string_view>& keys, std::vector<std::string_view>& values) {
  auto compact = [](const std::vector<std::string_view>& fields) {
    std::vector<std::string_view> out;
    for (std::string_view f : fields) {
      if (!isBlank(f)) out.push_back(f);
    }
    return out;
  };
  std::vector<std::string_view> k = compact(keys), v = compact(values);
  if (k.size() == v.size() && (k.size() != keys.size() || v.size() != values.size())) {
    keys = std::move(k);
    values = std::move(v);
  }
}

class TrcParser {
 public:
  TrcParser(std::string_view text, const std::string& source, const MarkerReadOptions& options)
      : lines_(text), source_(source), options_(options) {
    text_size_ = text.size();
  }

  TrcData parse() {
    if (text_size_ == 0) throw InputError(source_, "is not a TRC file: it is empty");
    readHeader();
    readRows();
    return std::move(data_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_, lines_.lineNumber(), message);
  }

  std::string_view headerLine(const char* what) {
    std::string_view line;
    if (!lines_.next(line)) {
      throw InputError(source_, lines_.lineNumber() + 1,
                       std::string("is not a TRC file: it ends inside the header, before the ") +
                           what + " line");
    }
    return line;
  }

  void readHeader() {
    // line 1: PathFileType 4 (X/Y/Z) <name>
    const std::string_view first = headerLine("PathFileType");
    std::string_view first_trimmed = first;
    if (first_trimmed.size() >= 3 && first_trimmed.substr(0, 3) == "\xEF\xBB\xBF") {
      first_trimmed.remove_prefix(3);  // UTF-8 byte order mark
    }
    if (trim(first_trimmed).substr(0, 12) != "PathFileType") {
      fail("is not a TRC file: the first line does not start with PathFileType");
    }

    // lines 2 and 3: header keys and their values
    std::vector<std::string_view> keys = splitTabs(headerLine("header keys"));
    const std::size_t keys_line = lines_.lineNumber();
    std::vector<std::string_view> values = splitTabs(headerLine("header values"));
    const std::size_t values_line = lines_.lineNumber();
    alignHeaderFields(keys, values);
    auto value = [&](std::string_view key, bool required) -> std::string_view {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (trim(keys[i]) != key) continue;
        if (i < values.size() && !trim(values[i]).empty()) return trim(values[i]);
        throw InputError(source_, values_line,
                         "header value for " + std::string(key) + " is missing");
      }
      if (required) {
        throw InputError(source_, keys_line,
                         "is not a TRC file: header key " + std::string(key) + " is missing");
      }
      return {};
    };
    auto positiveRate = [&](std::string_view key, std::string_view text) {
      double rate = 0;
      if (!parseDouble(text, rate) || !std::isfinite(rate) || rate <= 0) {
        throw InputError(source_, values_line,
                         std::string(key) + " " + inQuotes(text) + " is not a positive number");
      }
      return rate;
    };
    auto count = [&](std::string_view key, std::string_view text, long max) {
      long n = 0;
      if (!parseLong(text, n) || n < 0 || n > max) {
        throw InputError(source_, values_line,
                         std::string(key) + " " + inQuotes(text) + " is not a valid count");
      }
      return n;
    };

    const std::string_view rate_text = value("DataRate", true);
    data_.data_rate_hz = positiveRate("DataRate", rate_text);
    const std::string_view camera_text = value("CameraRate", false);
    data_.camera_rate_hz =
        camera_text.empty() ? data_.data_rate_hz : positiveRate("CameraRate", camera_text);
    num_frames_ = count("NumFrames", value("NumFrames", true), std::numeric_limits<long>::max());
    const long num_markers = count("NumMarkers", value("NumMarkers", true), kMaxMarkers);
    const std::string_view units = value("Units", true);
    scale_ = unitScaleToMm(units);
    if (scale_ == 0.0) {
      throw InputError(source_, values_line,
                       "unknown units " + inQuotes(units) + "; expected mm, cm or m");
    }
    data_.units = std::string(units);

    // line 4: Frame# Time label1 '' '' label2 '' '' ...
    const std::vector<std::string_view> names = splitTabs(headerLine("marker label"));
    if (names.size() < 2 || trim(names[0]) != "Frame#" || trim(names[1]) != "Time") {
      fail("is not a TRC file: the marker label line does not start with Frame# and Time");
    }
    std::unordered_set<std::string_view> seen;
    for (std::size_t i = 2; i < names.size(); ++i) {
      const std::string_view label = trim(names[i]);
      if (label.empty()) continue;
      if (!seen.insert(label).second) fail("marker label " + inQuotes(label) + " appears twice");
      data_.labels.emplace_back(label);
    }
    if (data_.labels.size() != static_cast<std::size_t>(num_markers)) {
      fail("header says NumMarkers " + std::to_string(num_markers) + " but this line names " +
           std::to_string(data_.labels.size()) + " marker labels");
    }

    // line 5: the X1 Y1 Z1 ... axis names; only its presence is checked
    headerLine("X/Y/Z column name");
  }

  // The rows, in chunks parsed in parallel into their place in the arrays (rows_parallel.h).
  void readRows() {
    const std::size_t markers = data_.labels.size();
    const RowLayout layout{markers, 2 + 3 * markers, scale_, &data_.labels};
    const std::vector<RowChunk> chunks = parseRowChunks(lines_.rest(), lines_.lineNumber(), layout,
                                                        source_, options_.threads, data_);
    for (const RowChunk& c : chunks) data_.zero_gaps += c.zero_gaps;
    const std::size_t found = data_.times_s.size();
    const auto declared = static_cast<std::size_t>(num_frames_);
    if (found < declared) {
      if (!options_.allow_truncated) throw InputError(source_, truncationMessage(declared, found));
      data_.header_frames = declared;
    }
  }

  LineReader lines_;
  const std::string& source_;
  MarkerReadOptions options_;
  std::size_t text_size_ = 0;
  long num_frames_ = 0;
  double scale_ = 1.0;
  TrcData data_;
};

}  // namespace

std::optional<std::size_t> TrcData::findLabel(std::string_view label) const {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) return i;
  }
  return std::nullopt;
}

TrcData parseTrc(std::string_view text, const std::string& source,
                 const MarkerReadOptions& options) {
  return TrcParser(text, source, options).parse();
}

TrcData readTrc(const std::filesystem::path& path, const MarkerReadOptions& options) {
  const MappedFile file(path, "a TRC file");
  return parseTrc(file.bytes(), path.string(), options);
}

std::string truncationWarning(const TrcData& data, const std::string& source) {
  if (data.header_frames <= data.frameCount()) return "";
  return source + ": is truncated: the header says " + std::to_string(data.header_frames) +
         " frames, the file holds " + std::to_string(data.frameCount()) + "; read the " +
         std::to_string(data.frameCount()) + " frames it holds (--allow-truncated)";
}

std::string truncationMessage(std::size_t header_frames, std::size_t held) {
  return "is truncated: the header says " + std::to_string(header_frames) +
         " frames, the file holds " + std::to_string(held) +
         " (--allow-truncated reads the frames it holds)";
}

}  // namespace romscope
