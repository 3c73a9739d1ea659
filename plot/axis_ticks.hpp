// Where an axis puts its ticks and what they say: "nice" steps (1, 2 or 5 times a power of ten)
// on linear axes, whole decades on log axes, and the unit a length reads best in (m or mm).
#pragma once

#include <string>
#include <vector>

namespace kinelab::plot {

/// The step 1, 2 or 5 x 10^k that cuts `span` (> 0) into at most `max_ticks` intervals, and
/// at least max_ticks / 2.5 of them. niceStep(1.0, 5) = 0.2; niceStep(37, 5) = 10.
double niceStep(double span, int max_ticks);

/// The multiples of niceStep(hi - lo, max_ticks) inside [lo, hi] (ends included, to a rounding).
std::vector<double> linearTicks(double lo, double hi, int max_ticks);

/// The decades 10^e inside [10^lo_exponent, 10^hi_exponent], every one when there are at most
/// `max_ticks`, else every second, fifth, ... one. Returns the exponents.
std::vector<int> decadeTicks(double lo_exponent, double hi_exponent, int max_ticks);

/// A tick's text with as many decimals as `step` needs ("0.25", "-90", "1.5"), in scientific
/// notation for very large or small steps ("2e-05"); a value within a step's 1e-9 of zero is "0".
std::string tickLabel(double value, double step);
/// "1e-9", "1e0", "1e3".
std::string decadeLabel(int exponent);

/// How an axis in `unit` shows values whose largest magnitude is `magnitude`: lengths (and speeds)
/// under 0.1 m read in mm, under 0.1 mm in µm, under 0.1 µm in nm. Returns the unit shown and the
/// factor from the unit given to it.
struct ShownUnit {
  std::string unit;
  double factor = 1.0;
};
ShownUnit shownUnit(const std::string& unit, double magnitude);

}  // namespace kinelab::plot
