// A file that is not there, told apart from a file that is wrong, for Python's FileNotFoundError;
// a choice by name, refused with the choices.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "name_table.hpp"

namespace kinelab::python {

struct MissingFile : std::runtime_error {
  explicit MissingFile(const std::string& message) : std::runtime_error(message) {}
};

/// Throws MissingFile ("no WHAT file PATH") when `name_or_path` is a file's path (not a built-in
/// name) and no file is there.
void requireFileIfPath(const std::string& name_or_path, const std::string& what);

/// The value `text` names in `table`; else a ValueError naming the argument `what` and the choices.
template <typename Enum, std::size_t N>
Enum choiceOf(const NameTable<Enum, N>& table, const std::string& text, const char* what) {
  if (const std::optional<Enum> value = table.parse(text)) return *value;
  throw pybind11::value_error(std::string(what) + ": '" + text + "' is not one of " + table.list());
}

}  // namespace kinelab::python
