#pragma once
// Shared by the io tests: run f and return the InputError message it throws.
#include <functional>
#include <string>

#include "core/io/input_error.h"

namespace romscope::test {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<wrong exception type> ") + e.what();
  }
  return "<no exception>";
}

}  // namespace romscope::test
