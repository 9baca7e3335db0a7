#pragma once
// A subcommand's body run with the exit codes of commands.h: a usage error is 2, any other
// failure 1, each printed as "romscope NAME: message".
#include <cstdio>
#include <exception>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/io/output_file.h"

namespace romscope::app {

template <typename Options>
int guarded(const char* name, int (*body)(const Options&), const Options& o) {
  try {
    return body(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "romscope %s: %s\n", name, e.what());
    return kExitUsage;
  } catch (const OutputRefused& e) {  // an output that would destroy an input: a usage error
    std::fprintf(stderr, "romscope %s: %s\n", name, e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope %s: %s\n", name, e.what());
    return kExitData;
  }
}

}  // namespace romscope::app
