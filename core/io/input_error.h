#pragma once
// The one exception type for bad input: files, command-line values, carrier definitions.
// what() is a complete sentence that names the source and, where known, the line.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace romscope {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& message)
      : std::runtime_error(source + ": " + message) {}
  InputError(const std::string& source, std::size_t line, const std::string& message)
      : std::runtime_error(source + ":" + std::to_string(line) + ": " + message) {}
};

}  // namespace romscope
