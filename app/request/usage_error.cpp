// Checking what the user typed or asked for.
#include "usage_error.hpp"

#include <cmath>

#include "file_error.hpp"

namespace kinelab {

double finiteNumber(const std::string& text, const std::string& what) {
  const std::optional<double> value = parseNumber(text);
  if (!value) throw UsageError(what + ": " + quote(text) + " is not a number");
  if (!std::isfinite(*value)) throw UsageError(what + ": " + quote(text) + " is not a finite number");
  return *value;
}

void requireInRange(const std::string& what, const NumberRange& range, double value) {
  if (const std::string problem = rangeProblem(range, value); !problem.empty()) throw UsageError(what + ": " + problem);
}

double checkedNumber(const std::string& text, const std::string& what, const NumberRange& range, double scale) {
  const double value = finiteNumber(text, what) * scale;
  requireInRange(what, range, value);
  return value;
}

}  // namespace kinelab
