// Sine and cosine of one angle together, the innermost cost of every kinematic loop.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace kinelab {

/// A double's bits and back: std::bit_cast, which the page's libc++ (emscripten 3.1.6) lacks.
inline std::uint64_t bitsOf(double v) { return __builtin_bit_cast(std::uint64_t, v); }
inline double doubleOf(std::uint64_t bits) { return __builtin_bit_cast(double, bits); }

/// The kernel of sinCos for |x| < 1e5, branch-free so that loops over it vectorise.
inline void sinCosKernel(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPio2Part3 = 2.02226624871116645580e-21;  // next 33 bits
  // Adding 1.5 * 2^52 rounds to an integer, which then sits in the mantissa's low bits as 2^51 + k.
  constexpr double kRoundingShift = 0x1.8p52;
  const double shifted = x * kTwoOverPi + kRoundingShift;
  const double k = shifted - kRoundingShift;
  const double r = ((x - k * kPio2Part1) - k * kPio2Part2) - k * kPio2Part3;
  const double z = r * r;
  const double sin_r = r + z * r *
                               (-1.66666666666666324348e-01 +
                                z * (8.33333333332248946124e-03 +
                                     z * (-1.98412698298579493134e-04 +
                                          z * (2.75573137070700676789e-06 +
                                               z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double tail = z * z *
                      (4.16666666666666019037e-02 +
                       z * (-1.38888888888741095749e-03 +
                            z * (2.48015872894767294178e-05 +
                                 z * (-2.75573143513906633035e-07 +
                                      z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double half_z = 0.5 * z;
  const double w = 1.0 - half_z;
  const double cos_r = w + (((1.0 - w) - half_z) + tail);
  // Quadrant k mod 4 (the shifted value's two low bits): (sin, cos) = (s_r, c_r), (c_r, -s_r),
  // (-s_r, -c_r), (-c_r, s_r). A choice by mask and a sign bit flipped, in integer operations the
  // loops vectorise: a third of the kernel's time when this was done in double arithmetic.
  const std::uint64_t quadrant = bitsOf(shifted);
  const std::uint64_t odd = -(quadrant & 1);  // all ones in quadrants 1 and 3
  const std::uint64_t sin_sign = (quadrant & 2) << 62;
  const std::uint64_t cos_sign = ((quadrant + 1) & 2) << 62;
  const std::uint64_t sin_bits = bitsOf(sin_r), cos_bits = bitsOf(cos_r);
  s = doubleOf(((cos_bits & odd) | (sin_bits & ~odd)) ^ sin_sign);
  c = doubleOf(((sin_bits & odd) | (cos_bits & ~odd)) ^ cos_sign);
}

/// sin(x) and cos(x) to within about 1 ulp, inline for |x| < 1e5 (every joint angle): Cody-Waite
/// reduction by pi/2 in three parts and fdlibm's minimax kernels on [-pi/4, pi/4]
/// (__kernel_sin/__kernel_cos). About 3x faster than the libm calls, which it falls back to for
/// huge or non-finite x. Tests compare it with std::sin/std::cos.
inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  sinCosKernel(x, s, c);
}

/// Turns (s, c) = (sin x, cos x) into (sin(x + step), cos(x + step)) for a small step (|step| <
/// 0.05): the angle-sum formulas with the step's sine and cosine from their Taylor series, whose
/// first omitted terms (step^9/9!, step^10/10!) lie below rounding there. Four multiply-adds deep,
/// against a fresh sinCos's dozen and more: what an integration loop, moving every joint a little
/// each step, waits on.
inline void advanceSinCos(double step, double& s, double& c) {
  // Factors as multiplications: a division by a constant stays a division without -ffast-math.
  const double d2 = step * step;
  const double sin_step = step * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
  const double cos_step_minus_1 =
      d2 * -0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0) * (1.0 - d2 * (1.0 / 56.0))));
  const double s_next = s + (s * cos_step_minus_1 + c * sin_step);
  c = c + (c * cos_step_minus_1 - s * sin_step);
  s = s_next;
}

/// sinCos over n angles; when all are in the kernel's range the loop has no branch and vectorises.
inline void sinCosArray(const double* x, double* s, double* c, int n) {
  bool in_range = true;
  for (int i = 0; i < n; ++i) in_range &= std::abs(x[i]) < 1e5;
  if (!in_range) {
    for (int i = 0; i < n; ++i) sinCos(x[i], s[i], c[i]);
    return;
  }
  for (int i = 0; i < n; ++i) sinCosKernel(x[i], s[i], c[i]);
}

/// atan2(y, x) in [-pi, pi] to within a few ulp, inline: Cephes' atan kernel (rational minimax on
/// |t| <= 0.66) after reducing (|y|, |x|) straight to t with one division, so a call costs two
/// divisions. Non-finite input falls back to std::atan2. Tests compare it with std::atan2.
inline double atan2Fast(double y, double x) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::atan2(y, x);
  constexpr double kTan3PiOver8 = 2.41421356237309504880;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return std::atan2(y, x);  // signed zeros: let libm decide
  double base = 0.0, correction = 0.0, t;
  if (ay > kTan3PiOver8 * ax) {  // angle in (3pi/8, pi/2]
    base = std::numbers::pi / 2;
    correction = kMoreBits;
    t = -ax / ay;
  } else if (ay > 0.66 * ax) {  // around pi/4
    base = std::numbers::pi / 4;
    correction = 0.5 * kMoreBits;
    t = (ay - ax) / (ay + ax);
  } else {
    t = ay / ax;
  }
  const double z = t * t;
  const double p =
      (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
       1.228866684490136173410e2) *
          z -
      6.485021904942025371773e1;
  const double q =
      ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
       4.853903996359136964868e2) *
          z +
      1.945506571482613964425e2;
  double angle = base + (t * (z * p / q) + t + correction);  // atan(ay / ax) in [0, pi/2]
  if (std::signbit(x)) angle = std::numbers::pi - angle;
  return std::signbit(y) ? -angle : angle;
}

}  // namespace kinelab
