// The documented ranges of user-given numbers, and their messages.
#include "number_range.hpp"

#include "decimal_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace kinelab {
namespace {

std::string boundText(double value, bool whole) { return whole ? countText(value) : numberText(value); }

std::string withUnit(const std::string& text, const NumberRange& range) {
  return *range.unit ? text + " " + range.unit : text;
}

}  // namespace

void checkInRange(const NumberRange& range, double value, const std::string& what) {
  if (const std::string problem = rangeProblem(range, value); !problem.empty())
    throw std::invalid_argument(what + " " + problem);
}

std::optional<double> parseNumber(const std::string& text) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [end, error] = parseDouble(first, last, value);
  if (first == last || end != last) return std::nullopt;
  // Beyond double's range: strtod says which way (infinity, or zero for an underflow).
  if (error == std::errc::result_out_of_range) return std::strtod(std::string(first, last).c_str(), nullptr);
  if (error != std::errc()) return std::nullopt;
  return value;
}

std::string countText(double value) {
  if (std::abs(value) >= 1e15 || value != std::floor(value)) return numberText(value);
  std::string digits = std::to_string(static_cast<long long>(std::abs(value)));
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), ",");
  return (value < 0 ? "-" : "") + digits;
}

std::string numberText(double value) {
  int precision = shortestGeneralPrecision(value);
  // Plain digits up to 9,999,999 ("3600", not "3.6e+03"); an exponent beyond.
  const double magnitude = std::abs(value);
  if (std::isfinite(value) && magnitude >= 1.0 && magnitude < 1e7)
    precision = std::max(precision, static_cast<int>(std::floor(std::log10(magnitude))) + 1);
  char buffer[32];
  return {buffer, formatDouble(buffer, buffer + sizeof buffer, value, precision).ptr};
}

std::string rangeText(const NumberRange& range) {
  if (range.whole) return withUnit(boundText(range.lowest, true) + " to " + boundText(range.highest, true), range);
  return withUnit((range.lowest_excluded ? "(" : "[") + boundText(range.lowest, false) + ", " +
                      boundText(range.highest, false) + "]",
                  range);
}

std::string rangeProblem(const NumberRange& range, double value) {
  // Written so that NaN fails both bounds.
  const bool too_low = range.lowest_excluded ? !(value > range.lowest) : !(value >= range.lowest);
  const bool too_high = !(value <= range.highest);
  const bool fraction = range.whole && std::isfinite(value) && value != std::floor(value);
  if (!too_low && !too_high && !fraction) return "";
  const std::string given = withUnit(numberText(value), range);
  if (fraction) return "must be a whole number from " + rangeText(range) + ", got " + given;
  if (range.whole) return "must be from " + rangeText(range) + ", got " + given;
  return "must lie in " + rangeText(range) + ", got " + given;
}

}  // namespace kinelab
