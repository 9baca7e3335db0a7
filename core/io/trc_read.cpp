// TRC reader: one read of the whole file, then a single pass over std::string_view lines with
// std::from_chars; no allocation per row or cell (docs/architecture.md §5.6).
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
#include "core/io/json_text.h"
#include "core/io/trc.h"

namespace romscope {

namespace {

constexpr double kMaxAbsCoordMm = 1e6;
constexpr long kMaxMarkers = 100000;

// Lines of the text with their 1-based numbers; a trailing '\r' is removed.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* begin = text_.data() + pos_;
    const std::size_t left = text_.size() - pos_;
    const void* nl = std::memchr(begin, '\n', left);
    std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : left;
    pos_ += nl ? len + 1 : len;
    if (len > 0 && begin[len - 1] == '\r') --len;
    line = std::string_view(begin, len);
    ++line_no_;
    return true;
  }
  std::size_t lineNumber() const { return line_no_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool isBlank(std::string_view s) {
  return trim(s).empty();
}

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

// Whole-cell double parse; accepts an optional leading '+' and surrounding spaces.
bool parseDouble(std::string_view cell, double& out) {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, out);
  return ec == std::errc() && ptr == end;
}

// Whole-cell integer parse; also accepts an integral value written as a decimal ("12.0").
bool parseLong(std::string_view cell, long& out) {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, out);
  if (ec == std::errc() && ptr == end) return true;
  double d = 0;
  if (!parseDouble(cell, d) || !std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 1e15) {
    return false;
  }
  out = static_cast<long>(d);
  return true;
}

bool isNanText(std::string_view cell) {
  cell = trim(cell);
  return cell.size() == 3 && (cell[0] == 'n' || cell[0] == 'N') &&
         (cell[1] == 'a' || cell[1] == 'A') && (cell[2] == 'n' || cell[2] == 'N');
}

std::string inQuotes(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  out.append(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  out += "'";
  return out;
}

std::string formatNumber(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("?");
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

const char* axisName(std::size_t axis) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return kNames[axis];
}

std::string fieldDescription(std::size_t markers) {
  return "Frame#, Time and X/Y/Z for " + std::to_string(markers) +
         (markers == 1 ? " marker" : " markers");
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

  void readRows() {
    const std::size_t markers = data_.labels.size();
    const std::size_t expected = 2 + 3 * markers;
    // never reserve more than the text could hold (each field needs at least its tab)
    const std::size_t max_rows = text_size_ / expected + 1;
    const std::size_t reserve = std::min(static_cast<std::size_t>(num_frames_), max_rows);
    data_.frame_numbers.reserve(reserve);
    data_.times_s.reserve(reserve);
    data_.coords_mm.reserve(reserve * markers * 3);

    std::string_view line;
    while (lines_.next(line)) {
      if (line.empty() || isBlank(line)) continue;
      parseRow(line, markers, expected);
    }
    const std::size_t found = data_.times_s.size();
    const auto declared = static_cast<std::size_t>(num_frames_);
    if (found < declared) {
      if (!options_.allow_truncated) throw InputError(source_, truncationMessage(declared, found));
      data_.header_frames = declared;
    }
  }

  void parseRow(std::string_view line, std::size_t markers, std::size_t expected) {
    std::size_t fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), '\t')) + 1;
    if (fields == expected + 1 && trim(line.substr(line.rfind('\t') + 1)).empty()) {
      line = line.substr(0, line.rfind('\t'));  // one extra trailing empty field
      fields = expected;
    }
    if (fields != expected) {
      fail("row has " + std::to_string(fields) + " fields, expected " + std::to_string(expected) +
           " (" + fieldDescription(markers) + ")");
    }

    const char* p = line.data();
    const char* const end = line.data() + line.size();
    auto nextCell = [&]() {
      const char* tab =
          static_cast<const char*>(std::memchr(p, '\t', static_cast<std::size_t>(end - p)));
      const char* cell_end = tab ? tab : end;
      const std::string_view cell(p, static_cast<std::size_t>(cell_end - p));
      p = tab ? tab + 1 : end;
      return cell;
    };

    const std::string_view frame_cell = nextCell();
    long frame = 0;
    if (!parseLong(frame_cell, frame)) {
      fail("column 1 (Frame#): " + inQuotes(frame_cell) + " is not a frame number");
    }
    const std::string_view time_cell = nextCell();
    double time = 0;
    if (!parseDouble(time_cell, time) || !std::isfinite(time)) {
      fail("column 2 (Time): " + inQuotes(time_cell) + " is not a finite time");
    }
    if (!data_.times_s.empty() && !(time > data_.times_s.back())) {
      fail("time " + formatNumber(time) + " s is not after the previous row's " +
           formatNumber(data_.times_s.back()) + " s");
    }

    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t m = 0; m < markers; ++m) {
      double xyz[3];
      bool missing[3];
      for (std::size_t a = 0; a < 3; ++a) {
        const std::string_view cell = nextCell();
        missing[a] = false;
        if (cell.empty() || isBlank(cell)) {
          missing[a] = true;
          xyz[a] = kNaN;
          continue;
        }
        double v = 0;
        if (!parseDouble(cell, v)) {
          fail("column " + std::to_string(3 + 3 * m + a) + " (" + axisName(a) + " of marker " +
               inQuotes(data_.labels[m]) + "): " + inQuotes(cell) + " is not a number");
        }
        if (std::isnan(v) && isNanText(cell)) {
          missing[a] = true;
          xyz[a] = kNaN;
          continue;
        }
        v *= scale_;
        if (!std::isfinite(v) || std::fabs(v) > kMaxAbsCoordMm) {
          fail("column " + std::to_string(3 + 3 * m + a) + " (" + axisName(a) + " of marker " +
               inQuotes(data_.labels[m]) + "): " + inQuotes(cell) +
               " is out of range (|value| must be at most 1e6 mm)");
        }
        xyz[a] = v;
      }
      const int n_missing = int(missing[0]) + int(missing[1]) + int(missing[2]);
      if (n_missing != 0 && n_missing != 3) {
        std::string which;
        for (std::size_t a = 0; a < 3; ++a) {
          if (!missing[a]) continue;
          if (!which.empty()) which += " and ";
          which += axisName(a);
        }
        fail("marker " + inQuotes(data_.labels[m]) + " has only some of X/Y/Z (" + which +
             (n_missing == 1 ? " is" : " are") + " empty); a missing sample needs all three empty");
      }
      // exactly (0, 0, 0) is how converters that drop the C3D residual write a gap
      if (n_missing == 0 && xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0) {
        xyz[0] = xyz[1] = xyz[2] = kNaN;
        ++data_.zero_gaps;
      }
      data_.coords_mm.insert(data_.coords_mm.end(), xyz, xyz + 3);
    }
    data_.frame_numbers.push_back(frame);
    data_.times_s.push_back(time);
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
  return parseTrc(json_text::readFile(path, "a TRC file"), path.string(), options);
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
