#pragma once
// The angle convention a command asks for: --sequence SEQ, or --joint J --side S [--mode M].
#include <optional>
#include <string>

#include "core/error/error.h"
#include "core/geometry/euler.h"
#include "core/joints/catalogue.h"

namespace romscope::app {

// A bad command-line value (core/error/error.h): the guard prints it and exits 2.
using romscope::UsageError;

struct AngleChoice {
  EulerSequence sequence;
  std::optional<JointPreset> preset;
};

AngleChoice chooseAngles(const std::optional<std::string>& sequence,
                         const std::optional<std::string>& joint,
                         const std::optional<std::string>& side, const std::string& mode);

}  // namespace romscope::app
