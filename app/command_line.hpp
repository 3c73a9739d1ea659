// Parsing of the command line: a command, positional values and --options.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "number_range.hpp"

namespace kinelab {

/// A usage error: printed as one line with a pointer to --help, exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// `text` (what the user typed for `what`) as a finite number, or a UsageError saying why.
double finiteNumber(const std::string& text, const std::string& what);
/// A UsageError ("--max-iter: must be from 1 to 100,000, got 2000000000") unless `value` lies in `range`.
void requireInRange(const std::string& what, const NumberRange& range, double value);
/// finiteNumber times `scale` (e.g. degrees to radians), within `range`.
double checkedNumber(const std::string& text, const std::string& what, const NumberRange& range, double scale = 1.0);

/// Options that take a value; every other "--x" is a flag. Values like "-0.5" are never options.
/// An option given twice is a UsageError (the second would silently win).
CommandLine parseCommandLine(int argc, const char* const argv[], const std::vector<std::string>& valued_options);

}  // namespace kinelab
