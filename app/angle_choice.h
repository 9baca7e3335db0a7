#pragma once
// The angle convention a command asks for: --sequence SEQ, or --joint J --side S [--mode M].
#include <optional>
#include <stdexcept>
#include <string>

#include "core/geometry/euler.h"
#include "core/joints/catalogue.h"

namespace romscope::app {

// A bad command-line value: the command prints it and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AngleChoice {
  EulerSequence sequence;
  std::optional<JointPreset> preset;
};

AngleChoice chooseAngles(const std::optional<std::string>& sequence,
                         const std::optional<std::string>& joint,
                         const std::optional<std::string>& side, const std::string& mode);

}  // namespace romscope::app
