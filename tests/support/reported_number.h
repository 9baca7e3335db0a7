#pragma once
// reportedNumber(text, marker): the number a command printed just before `marker` in its output
// ("241 frames written, 241 valid; …" → reportedNumber(err, " frames written, ") == 241), or -1
// when the marker is missing. How many frames a few seconds of tracking hold is the machine's
// pace (a loaded machine polls the tracker less often); that every one of them is a row, a
// recorded frame or an exported frame is the command's promise, so tests compare what a command
// wrote with what it reports, never with a count per second of wall time.
#include <string>

namespace romscope::test {

inline long reportedNumber(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  if (at == std::string::npos || at == 0) return -1;
  auto start = text.find_last_not_of("0123456789", at - 1);
  start = start == std::string::npos ? 0 : start + 1;
  if (start == at) return -1;  // no digits before the marker
  return std::stol(text.substr(start, at - start));
}

}  // namespace romscope::test
