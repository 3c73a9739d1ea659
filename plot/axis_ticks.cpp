// Nice tick steps, decades and tick labels.
#include "axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kinelab::plot {

double niceStep(double span, int max_ticks) {
  if (!(span > 0.0) || !std::isfinite(span) || max_ticks < 1)
    throw std::invalid_argument("niceStep: span " + std::to_string(span) + " and " + std::to_string(max_ticks) +
                                " ticks");
  const double rough = span / max_ticks;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double multiple : {1.0, 2.0, 5.0, 10.0})
    if (multiple * decade >= rough * (1.0 - 1e-12)) return multiple * decade;
  return 10.0 * decade;
}

std::vector<double> linearTicks(double lo, double hi, int max_ticks) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
  const double step = niceStep(hi - lo, max_ticks);
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step && ticks.size() < 1000; k += 1.0) ticks.push_back(k * step);
  return ticks;
}

std::vector<int> decadeTicks(double lo_exponent, double hi_exponent, int max_ticks) {
  if (!(hi_exponent > lo_exponent) || !std::isfinite(lo_exponent) || !std::isfinite(hi_exponent) || max_ticks < 1)
    return {};
  const int first = static_cast<int>(std::ceil(lo_exponent - 1e-9)),
            last = static_cast<int>(std::floor(hi_exponent + 1e-9));
  const int count = last - first + 1;
  int stride = 1;
  for (const int candidate : {1, 2, 3, 5, 10, 20, 50, 100})
    if ((stride = candidate) * max_ticks >= count) break;
  std::vector<int> ticks;
  for (int e = first; e <= last; ++e)
    if (((e % stride) + stride) % stride == 0) ticks.push_back(e);
  return ticks;
}

std::string tickLabel(double value, double step) {
  char text[32];
  if (std::abs(value) < step * 1e-9) return "0";
  const double magnitude = std::max(std::abs(value), step);
  if (step < 1e-4 || magnitude >= 1e6) {
    std::snprintf(text, sizeof text, "%.*g",
                  std::max(1, static_cast<int>(std::ceil(std::log10(magnitude / step) + 1e-9)) + 1), value);
    return text;
  }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string decadeLabel(int exponent) { return "1e" + std::to_string(exponent); }

ShownUnit shownUnit(const std::string& unit, double magnitude) {
  // A small length (an error after the transient) in the unit that gives it digits, not "1.1e-05 mm".
  if (unit != "m" && unit != "m/s") return {unit, 1.0};
  const std::string per = unit == "m/s" ? "/s" : "";
  if (magnitude < 1e-7) return {"nm" + per, 1e9};
  if (magnitude < 1e-4) return {"\u00B5m" + per, 1e6};
  if (magnitude < 0.1) return {"mm" + per, 1e3};
  return {unit, 1.0};
}

}  // namespace kinelab::plot
