// Timing laws.
#include "timing_law.hpp"

#include <algorithm>

namespace kinelab {

TimingSample evaluateTiming(TimingLaw law, double t, double T, double accel_fraction) {
  const double tau = std::clamp(t / T, 0.0, 1.0);
  TimingSample out;
  switch (law) {
    case TimingLaw::Linear: out = {tau, 1.0 / T, 0.0}; break;
    case TimingLaw::Cubic:
      out = {tau * tau * (3.0 - 2.0 * tau), 6.0 * tau * (1.0 - tau) / T, (6.0 - 12.0 * tau) / (T * T)};
      break;
    case TimingLaw::Quintic: {
      const double t2 = tau * tau, t3 = t2 * tau;
      out = {t3 * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * tau + t2) / T,
             60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (T * T)};
      break;
    }
    case TimingLaw::Trapezoidal: {
      const double f = std::clamp(accel_fraction, 1e-6, 0.5);
      const double v = 1.0 / (1.0 - f);  // cruise speed in s per unit tau
      const double a = v / f;            // acceleration in s per unit tau^2
      if (tau < f) {
        out = {0.5 * a * tau * tau, a * tau, a};
      } else if (tau <= 1.0 - f) {
        out = {0.5 * a * f * f + v * (tau - f), v, 0.0};
      } else {
        const double r = 1.0 - tau;
        out = {1.0 - 0.5 * a * r * r, a * r, -a};
      }
      out.s_dot /= T;
      out.s_ddot /= T * T;
      break;
    }
  }
  return out;
}

}  // namespace kinelab
