// Six significant digits, and degrees wrapped.
#include "value_text.hpp"

#include <cmath>
#include <sstream>

#include "angles.hpp"

namespace kinelab {

std::string valueText(double value) {
  std::ostringstream out;
  out.precision(6);
  out << (std::abs(value) < 1e-12 ? 0.0 : value);
  return out.str();
}

std::string degreesText(double radians) { return valueText(radToDeg(wrapToPi(radians))) + "°"; }

}  // namespace kinelab
