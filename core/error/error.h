#pragma once
// romscope's one error vocabulary: every exception a command can end with is a romscope::Error
// of one kind, and the kind alone decides the process exit code (one table, error.cpp).
// Error derives from std::runtime_error, so `catch (const std::runtime_error&)` keeps working.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace romscope {

enum class ErrorKind {
  Input,        // a file or value that cannot be read or makes no sense
  Usage,        // a command line that asks for something impossible; an output that is an input
  Device,       // the tracker or its serial/network link
  Store,        // the records store (SQLite / PostgreSQL)
  Calibration,  // a calibration that its data cannot determine
  Grade,        // readings that cannot be graded
  Stream,       // the OpenIGTLink server
  Signing,      // a report's signing key or signature
  Display,      // no display for the visualiser
  Internal,     // anything else (out of memory, a bug)
};

// The one exit-code table: 0 is success; 2 a usage error; 1 every other kind. These codes are
// documented (docs/errors.md) and scripts depend on them: change them only with the docs.
constexpr int exitCode(ErrorKind kind) {
  return kind == ErrorKind::Usage ? 2 : 1;
}
// "input", "usage", ...: the kind's name as docs/errors.md lists it.
const char* kindName(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  // what() is "SOURCE: message"; source() and line() keep where it came from.
  Error(ErrorKind kind, const std::string& source, const std::string& message)
      : std::runtime_error(source + ": " + message), kind_(kind), source_(source) {}
  // what() is "SOURCE:LINE: message".
  Error(ErrorKind kind, const std::string& source, std::size_t line, const std::string& message)
      : std::runtime_error(source + ":" + std::to_string(line) + ": " + message),
        kind_(kind),
        source_(source),
        line_(line) {}

  ErrorKind kind() const noexcept { return kind_; }
  const std::string& source() const noexcept { return source_; }  // empty when none
  std::size_t line() const noexcept { return line_; }             // 0 when none

 private:
  ErrorKind kind_;
  std::string source_;
  std::size_t line_ = 0;
};

// A command line that asks for something impossible or contradictory; exit 2.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(ErrorKind::Usage, what) {}
};

}  // namespace romscope
