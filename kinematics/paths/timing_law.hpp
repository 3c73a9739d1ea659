// Timing laws: how the path parameter s in [0, 1] advances over a segment's duration.
#pragma once

#include <string>

#include "name_table.hpp"

namespace kinelab {

enum class TimingLaw {
  Linear,       ///< s = t/T: constant speed, velocity jumps at the ends (the seed's law)
  Trapezoidal,  ///< constant acceleration, cruise, constant deceleration; zero end velocity
  Cubic,        ///< s = 3 tau^2 - 2 tau^3: zero end velocity
  Quintic,      ///< s = 10 tau^3 - 15 tau^4 + 6 tau^5: zero end velocity and acceleration
};

inline constexpr NameTable<TimingLaw, 4> kTimingLawNames{{{{TimingLaw::Linear, "linear"},
                                                           {TimingLaw::Trapezoidal, "trapezoidal"},
                                                           {TimingLaw::Cubic, "cubic"},
                                                           {TimingLaw::Quintic, "quintic"}}}};
inline const char* timingLawName(TimingLaw law) { return kTimingLawNames.name(law); }

/// s and its first two time derivatives (1/s, 1/s^2) at time t in [0, T].
struct TimingSample {
  double s = 0.0;
  double s_dot = 0.0;
  double s_ddot = 0.0;
};

/// The law at time t (clamped to [0, T]) for a segment of duration T > 0. `accel_fraction` is the
/// trapezoid's share of T spent accelerating (and again decelerating), in (0, 0.5]; the cruise
/// speed is then 1 / (T (1 - accel_fraction)).
TimingSample evaluateTiming(TimingLaw law, double t, double duration, double accel_fraction = 0.25);

}  // namespace kinelab
