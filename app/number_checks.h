#pragma once
// One check for every number on the command line: it must be a finite number within what the
// joint or the device allows. CLI11's own Range lets NaN through (every comparison with NaN is
// false), so `--seconds nan` used to run forever; this check refuses NaN and infinities and names
// the allowed range in its message ("--seconds: nan is not a number from 0 to 86400 s").
#include <string>

#include <CLI/CLI.hpp>

namespace romscope::app {

// The allowed range of a number option: [min, max] in `unit` ("s", "mm", "°", "" for a count).
struct NumberRange {
  double min = 0, max = 0;
  std::string unit;
};

// "from 0 to 86400 s"
std::string describeRange(const NumberRange& range);

// Empty when `text` is a finite number within `range`; else why not, e.g. "nan is not a finite
// number (from 0 to 86400 s)". CLI11 puts the option's name in front.
std::string numberProblem(const std::string& text, const NumberRange& range);

// A CLI11 check for add_option(...)->check(finiteIn(0, 86400, "s")).
CLI::Validator finiteIn(double min, double max, std::string unit = "");

}  // namespace romscope::app
