// Parsing of the command line: a command, positional values and --options.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "name_table.hpp"
#include "number_range.hpp"
#include "usage_error.hpp"

namespace kinelab {

struct CommandLine {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  ///< "--max-iter 50" -> {"max-iter", "50"}; flags map to ""

  bool flag(const std::string& name) const { return options.count(name) > 0; }
  /// Rejects any option not in `allowed`, naming it.
  void allowOnly(const std::vector<std::string>& allowed) const;
  /// Positional argument `index` as a number times `scale` (e.g. degrees to radians), which must
  /// lie within `range`; `what` names it in the error.
  double number(std::size_t index, const std::string& what, const NumberRange& range, double scale = 1.0) const;
  /// --name as a number within `range` (a whole number when the range is whole), or `fallback`
  /// when the option is absent.
  double numberOption(const std::string& name, double fallback, const NumberRange& range) const;
  long countOption(const std::string& name, long fallback, const NumberRange& range) const {
    return static_cast<long>(numberOption(name, static_cast<double>(fallback), range));
  }
  std::string textOption(const std::string& name, const std::string& fallback = "") const;
};

/// --option's value as the value it names in `table`, or none when the option is absent; a
/// UsageError listing the names for any other value.
template <class Enum, std::size_t N>
std::optional<Enum> choiceIfGiven(const CommandLine& line, const std::string& option, const NameTable<Enum, N>& table) {
  if (!line.options.count(option)) return std::nullopt;
  const std::string value = line.textOption(option);
  const std::optional<Enum> chosen = table.parse(value);
  if (!chosen) throw UsageError("--" + option + ": '" + value + "' is not one of " + table.list());
  return chosen;
}

/// Options that take a value; every other "--x" is a flag. Values like "-0.5" are never options.
/// An option given twice is a UsageError (the second would silently win).
CommandLine parseCommandLine(int argc, const char* const argv[], const std::vector<std::string>& valued_options);

}  // namespace kinelab
