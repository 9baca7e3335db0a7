#include "app/number_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace romscope::app {
namespace {

// 86400, 0.5, 1e-06 → "86400", "0.5", "0.000001": the shortest form that reads back exactly
std::string shortNumber(double value) {
  char buf[40];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {  // whole numbers in full
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

}  // namespace

std::string describeRange(const NumberRange& range) {
  return "from " + shortNumber(range.min) + " to " + shortNumber(range.max) +
         (range.unit.empty() ? ""
                             : (range.unit == "°" || range.unit == "%" ? "" : " ") + range.unit);
}

std::string numberProblem(const std::string& text, const NumberRange& range) {
  const std::string allowed = describeRange(range);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    return "\"" + text + "\" is not a number (allowed: " + allowed + ")";
  if (!std::isfinite(value) || errno == ERANGE)
    return text + " is not a finite number (allowed: " + allowed + ")";
  if (value < range.min || value > range.max)
    return text + " is out of range (allowed: " + allowed + ")";
  return "";
}

CLI::Validator finiteIn(double min, double max, std::string unit) {
  NumberRange range{min, max, std::move(unit)};
  const std::string description = "NUMBER " + describeRange(range);
  return CLI::Validator([range](std::string& text) { return numberProblem(text, range); },
                        description, "finite number");
}

}  // namespace romscope::app
