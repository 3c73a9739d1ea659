// Doubles to text and back, the one way every reader and writer does it: std::from_chars and
// std::to_chars where the standard library has them for floating point, else strtod and snprintf
// held to their rules (the browser build's libc++ 13 has neither for floating point).
#pragma once

#include <charconv>
#include <system_error>

namespace kinelab {

/// As std::from_chars(first, last, value) with chars_format::general: no leading space, sign '+'
/// or hexadecimal; `end` is one past the last character used; on result_out_of_range or
/// invalid_argument `value` is left alone.
std::from_chars_result parseDouble(const char* first, const char* last, double& value);

/// As std::to_chars(first, last, value): the shortest text that reads back as `value`. (Without
/// to_chars: the fewest %g digits that read back, which may choose the other of fixed and
/// exponent notation for the same digits.)
std::to_chars_result formatDouble(char* first, char* last, double value);
/// As std::to_chars(first, last, value, chars_format::general, precision), which is printf's %.*g.
std::to_chars_result formatDouble(char* first, char* last, double value, int precision);

/// The fewest significant digits (1 to 17) in printf's %g form that read back as `value`; 17 for
/// NaN, which reads back as nothing.
int shortestGeneralPrecision(double value);

}  // namespace kinelab
