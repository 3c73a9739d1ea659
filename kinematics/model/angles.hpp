// Angle units and wrapping: radians inside the code, degrees only at the edges (files, CLI, UI).
#pragma once

#include <cmath>
#include <numbers>

namespace kinelab {

constexpr double kPi = std::numbers::pi;
/// The factor from radians to degrees, for UI fields that show degrees and store radians.
constexpr double kDegreesPerRadian = 180.0 / kPi;

constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

/// Wraps an angle into (-pi, pi]. Example: wrapToPi(3*pi/2) == -pi/2.
inline double wrapToPi(double angle) {
  if (angle > -kPi && angle <= kPi) return angle;  // the common case, exact
  double wrapped;
  if (std::abs(angle) < 1e6) {
    // angle - k * 2 pi with 2 pi in two parts (Cody-Waite): exact to rounding for small k, inline.
    constexpr double kTwoPiHigh = 6.28318530717958623200e+00, kTwoPiLow = 2.44929359829470635445e-16;
    constexpr double kRoundingShift = 0x1.8p52;
    const double k = (angle * (1.0 / (2.0 * kPi)) + kRoundingShift) - kRoundingShift;
    wrapped = (angle - k * kTwoPiHigh) - k * kTwoPiLow;
  } else {
    wrapped = std::remainder(angle, 2.0 * kPi);
  }
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  if (wrapped > kPi) wrapped -= 2.0 * kPi;
  return wrapped;
}

/// How far apart two angles are, a whole turn being none: in [0, pi]. Example: 0.1 and 2 pi - 0.1 are 0.2 apart.
inline double angleApart(double a, double b) { return std::abs(wrapToPi(a - b)); }

}  // namespace kinelab
