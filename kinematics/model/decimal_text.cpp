// from_chars and to_chars, or strtod and snprintf in their place where libc++ lacks them.
#include "decimal_text.hpp"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace kinelab {

#ifdef __cpp_lib_to_chars

std::from_chars_result parseDouble(const char* first, const char* last, double& value) {
  return std::from_chars(first, last, value);
}
std::to_chars_result formatDouble(char* first, char* last, double value) { return std::to_chars(first, last, value); }
std::to_chars_result formatDouble(char* first, char* last, double value, int precision) {
  return std::to_chars(first, last, value, std::chars_format::general, precision);
}

#else

std::from_chars_result parseDouble(const char* first, const char* last, double& value) {
  // strtod also reads leading space, '+', hexadecimal and the locale's decimal point: refused here
  // as from_chars refuses them (Kinelab never changes the C locale from "C").
  const std::string text(first, last);
  const std::size_t digits = !text.empty() && text[0] == '-' ? 1 : 0;
  const bool hex =
      text.size() > digits + 1 && text[digits] == '0' && (text[digits + 1] == 'x' || text[digits + 1] == 'X');
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || text[0] == '+' || hex)
    return {first, std::errc::invalid_argument};
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {first, std::errc::invalid_argument};
  const char* stop = first + (end - text.c_str());
  if (errno == ERANGE) return {stop, std::errc::result_out_of_range};
  value = parsed;
  return {stop, std::errc()};
}

std::to_chars_result formatDouble(char* first, char* last, double value, int precision) {
  const int length = std::snprintf(first, static_cast<std::size_t>(last - first), "%.*g", precision, value);
  if (length < 0 || length >= last - first) return {last, std::errc::value_too_large};
  return {first + length, std::errc()};
}

std::to_chars_result formatDouble(char* first, char* last, double value) {
  return formatDouble(first, last, value, shortestGeneralPrecision(value));
}

#endif

int shortestGeneralPrecision(double value) {
  char text[32];
  for (int precision = 1; precision < 17; ++precision) {
    const std::to_chars_result written = formatDouble(text, text + sizeof text, value, precision);
    double back = 0.0;
    if (written.ec == std::errc() && parseDouble(text, written.ptr, back).ec == std::errc() && back == value)
      return precision;
  }
  return 17;
}

}  // namespace kinelab
