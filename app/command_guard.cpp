#include "app/command_guard.h"

#include <cstdio>
#include <exception>
#include <new>

#include "core/error/error.h"

namespace romscope::app {

void printCommandError(const char* name, const char* message) {
  if (name == nullptr || *name == '\0')
    std::fprintf(stderr, "romscope: %s\n", message);
  else
    std::fprintf(stderr, "romscope %s: %s\n", name, message);
}

int runGuarded(const char* name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    printCommandError(name, e.what());
    return exitCode(e.kind());
  } catch (const std::bad_alloc&) {
    printCommandError(name, "out of memory");
    return exitCode(ErrorKind::Internal);
  } catch (const std::exception& e) {  // a library's or a bug's: no kind of ours
    printCommandError(name, e.what());
    return exitCode(ErrorKind::Internal);
  }
}

}  // namespace romscope::app
