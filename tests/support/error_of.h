#pragma once
// errorOf<E>(f): run f and return the message of the E it throws, so a test can check what the
// message says. Another exception type or none gives a marker text that no expected message
// contains, so the check that follows fails and shows why.
#include <exception>
#include <functional>
#include <string>

namespace romscope::test {

template <class Expected>
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Expected& e) {
    return e.what();
  } catch (...) {  // not `catch (std::exception&)`: Expected may be std::exception itself
    try {
      throw;
    } catch (const std::exception& e) {
      return std::string("<wrong exception type> ") + e.what();
    } catch (...) {
      return "<wrong exception type>";
    }
  }
  return "<no exception>";
}

}  // namespace romscope::test
