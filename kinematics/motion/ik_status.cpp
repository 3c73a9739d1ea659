// Texts for IK outcomes.
#include "ik_status.hpp"

#include <sstream>

#include "angles.hpp"

namespace kinelab {

std::string limitBreachText(const Joint& joint, double value) {
  std::ostringstream out;
  out.precision(6);
  if (joint.isRevolute()) {
    out << joint.name << " = " << radToDeg(value) << " deg outside [" << radToDeg(joint.lower) << ", "
        << radToDeg(joint.upper) << "] deg";
  } else {
    out << joint.name << " = " << value << " m outside [" << joint.lower << ", " << joint.upper << "] m";
  }
  return out.str();
}

}  // namespace kinelab
