#pragma once
// A subcommand's body with its options, run through the one guard (command_guard.h).
#include "app/angle_choice.h"  // UsageError, which the bodies throw
#include "app/command_guard.h"
#include "app/commands.h"
#include "core/io/output_file.h"

namespace romscope::app {

template <typename Options>
int guarded(const char* name, int (*body)(const Options&), const Options& o) {
  return runGuarded(name, [&] { return body(o); });
}

}  // namespace romscope::app
