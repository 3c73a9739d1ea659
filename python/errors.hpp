// A file that is not there, told apart from a file that is wrong, for Python's FileNotFoundError.
#pragma once

#include <stdexcept>
#include <string>

namespace kinelab::python {

struct MissingFile : std::runtime_error {
  explicit MissingFile(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace kinelab::python
