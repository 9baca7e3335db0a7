#pragma once
// Shared by the io tests: run f and return the InputError message it throws (the shared
// errorOf<E> of tests/support, for the io tests' one exception type).
#include <functional>
#include <string>

#include "core/io/input_error.h"
#include "support/error_of.h"

namespace romscope::test {

inline std::string errorOf(const std::function<void()>& f) {
  return errorOf<InputError>(f);
}

}  // namespace romscope::test
