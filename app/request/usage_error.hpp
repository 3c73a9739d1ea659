// What the user asked for is not something Kinelab can do: a usage error (the command line prints
// it with a pointer to --help), and the checks of typed numbers that raise it.
#pragma once

#include <stdexcept>
#include <string>

#include "number_range.hpp"

namespace kinelab {

/// A usage error: printed as one line with a pointer to --help, exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` (what the user typed for `what`) as a finite number, or a UsageError saying why.
double finiteNumber(const std::string& text, const std::string& what);
/// A UsageError ("--max-iter: must be from 1 to 100,000, got 2000000000") unless `value` lies in `range`.
void requireInRange(const std::string& what, const NumberRange& range, double value);
/// finiteNumber times `scale` (e.g. degrees to radians), within `range`.
double checkedNumber(const std::string& text, const std::string& what, const NumberRange& range, double scale = 1.0);

}  // namespace kinelab
