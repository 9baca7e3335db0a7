// The one guard (app/command_guard.h): each kind's exit code, anything else internal; the app's
// exception types belong to the vocabulary (the core's: tests/core/error/error_test.cpp).
#include "app/command_guard.h"

#include <new>
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>

#include "app/angle_choice.h"
#include "app/gui/window.h"
#include "core/calibration/calibration_error.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"

using romscope::ErrorKind;

namespace {

template <class E>
int exitOf(const E& error) {
  return romscope::app::runGuarded("test", [&]() -> int { throw error; });
}

template <class E>
ErrorKind kindOf(const E& error) {
  const romscope::Error& base = error;
  return base.kind();
}

}  // namespace

TEST_CASE("guard: the body's own exit code passes through") {
  CHECK(romscope::app::runGuarded("test", [] { return 0; }) == 0);
  CHECK(romscope::app::runGuarded("test", [] { return 1; }) == 1);
}

TEST_CASE("guard: an error's kind picks the exit code") {
  CHECK(exitOf(romscope::UsageError("--x wants a number")) == 2);
  CHECK(exitOf(romscope::OutputRefused("--output is the input")) == 2);
  CHECK(exitOf(romscope::InputError("a.trc", 3, "bad")) == 1);
  CHECK(exitOf(romscope::CalibrationError("too little motion")) == 1);
  CHECK(exitOf(romscope::Error(ErrorKind::Device, "no reply")) == 1);
}

TEST_CASE("guard: std::bad_alloc and foreign exceptions are internal errors (exit 1)") {
  CHECK(exitOf(std::bad_alloc()) == romscope::exitCode(ErrorKind::Internal));
  CHECK(exitOf(std::invalid_argument("a library's")) == romscope::exitCode(ErrorKind::Internal));
  CHECK(romscope::exitCode(ErrorKind::Internal) == 1);
}

TEST_CASE("vocabulary: the app's exception types have their kind") {
  CHECK(kindOf(romscope::app::UsageError("bad")) == ErrorKind::Usage);
  CHECK(kindOf(romscope::app::NoDisplay("bad")) == ErrorKind::Display);
}
