// Numbers as the teaching texts write them (the checker's messages, the construction's sentences
// and labels): six significant digits, as the D-H table shows them.
#pragma once

#include <string>

namespace kinelab {

/// 6 significant digits, -0 and rounding's 1e-17 as 0: "0.15005", "-0.4318".
std::string valueText(double value);
/// An angle in degrees, wrapped into (-180, 180]: "90°".
std::string degreesText(double radians);

}  // namespace kinelab
