#pragma once
// The one exception type for bad input: files, command-line values, carrier definitions.
// what() is a complete sentence that names the source and, where known, the line.
#include <cstddef>
#include <string>

#include "core/error/error.h"

namespace romscope {

class InputError : public Error {
 public:
  InputError(const std::string& source, const std::string& message)
      : Error(ErrorKind::Input, source, message) {}
  InputError(const std::string& source, std::size_t line, const std::string& message)
      : Error(ErrorKind::Input, source, line, message) {}
};

}  // namespace romscope
