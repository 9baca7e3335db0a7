#pragma once
// A calibration that cannot be determined from its data (too little motion, missing landmarks,
// collinear points…). The message says what and, where it applies, which segment or trial.
#include <stdexcept>
#include <string>

namespace romscope {

class CalibrationError : public std::runtime_error {
 public:
  explicit CalibrationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace romscope
