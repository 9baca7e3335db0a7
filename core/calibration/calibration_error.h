#pragma once
// A calibration that cannot be determined from its data (too little motion, missing landmarks,
// collinear points…). The message says what and, where it applies, which segment or trial.
#include <string>

#include "core/error/error.h"

namespace romscope {

class CalibrationError : public Error {
 public:
  explicit CalibrationError(const std::string& what) : Error(ErrorKind::Calibration, what) {}
};

}  // namespace romscope
