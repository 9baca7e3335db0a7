#pragma once
// What the TRC reader's header and row parsers share (trc_read.cpp, trc_rows.cpp): lines with
// their numbers, whole-cell number parsing, and the pieces of its messages.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace romscope::trc_text {

inline constexpr double kMaxAbsCoordMm = 1e6;

// Lines of the text with their 1-based numbers; a trailing '\r' is removed.
class LineReader {
 public:
  explicit LineReader(std::string_view text, std::size_t first_line_no = 0)
      : text_(text), line_no_(first_line_no) {}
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
  std::string_view rest() const { return text_.substr(pos_); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
};

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline bool isBlank(std::string_view s) {
  return trim(s).empty();
}

// Whole-cell double parse; accepts an optional leading '+' and surrounding spaces.
inline bool parseDouble(std::string_view cell, double& out) {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return false;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, out);
  return ec == std::errc() && ptr == end;
}

// Whole-cell integer parse; also accepts an integral value written as a decimal ("12.0").
inline bool parseLong(std::string_view cell, long& out) {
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

inline bool isNanText(std::string_view cell) {
  cell = trim(cell);
  return cell.size() == 3 && (cell[0] == 'n' || cell[0] == 'N') &&
         (cell[1] == 'a' || cell[1] == 'A') && (cell[2] == 'n' || cell[2] == 'N');
}

inline std::string inQuotes(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  out.append(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  out += "'";
  return out;
}

inline std::string formatNumber(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("?");
}

inline const char* axisName(std::size_t axis) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return kNames[axis];
}

inline std::string fieldDescription(std::size_t markers) {
  return "Frame#, Time and X/Y/Z for " + std::to_string(markers) +
         (markers == 1 ? " marker" : " markers");
}

}  // namespace romscope::trc_text
