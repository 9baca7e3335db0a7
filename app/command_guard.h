#pragma once
// The one guard every command runs through: an error that ends a command is printed as
// "romscope CMD: message" (the message carries its source and line) and its kind picks the exit
// code from core/error's one table. Commands throw; they do not catch and print.
#include <functional>

namespace romscope::app {

// Runs body and returns its exit code, or the exit code of the error it ended with: a
// romscope::Error by its kind, std::bad_alloc or any other exception as ErrorKind::Internal.
// name: the command as typed ("analyze", "bench render"); empty for the visualiser ("romscope:").
int runGuarded(const char* name, const std::function<int()>& body);

// The message line itself, for errors reported outside a guarded body (CLI11's parse errors).
void printCommandError(const char* name, const char* message);

}  // namespace romscope::app
