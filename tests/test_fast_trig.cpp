// The inline sine/cosine against the C library's, over joint-angle ranges and beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "angles.hpp"
#include "fast_trig.hpp"

namespace kinelab::test {
namespace {

TEST(FastTrig, MatchesTheCLibraryToAFewUlp) {
  // |sin|, |cos| <= 1, so 4e-16 (under 2 ulp of 1) bounds a correct kernel; a wrong quadrant or
  // coefficient gives errors of order 1e-3 or more.
  std::mt19937_64 rng(61);
  double worst = 0.0;
  for (const double range : {0.8, 3.5, 10.0, 100.0, 1e4}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = angle(rng);
      double s, c;
      sinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LT(worst, 4e-16);
}

TEST(FastTrig, QuadrantBoundariesAndSpecialValues) {
  for (int k = -8; k <= 8; ++k) {
    for (const double delta : {-1e-12, 0.0, 1e-12}) {
      const double x = k * 1.5707963267948966 + delta;
      double s, c;
      sinCos(x, s, c);
      EXPECT_NEAR(s, std::sin(x), 4e-16) << x;
      EXPECT_NEAR(c, std::cos(x), 4e-16) << x;
    }
  }
  double s, c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);  // falls back to libm: NaN stays NaN
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sinCos(1e9, s, c);
  EXPECT_DOUBLE_EQ(s, std::sin(1e9));
}

TEST(FastTrig, AdvancingBySmallStepsFollowsTheCLibrary) {
  // One step of any size below 0.05 rad is exact to rounding (2 ulp of 1); 256 random steps, as
  // CLIK takes between fresh computations, drift by a few ulp at most. A wrong series term shows
  // as 1e-12 (the step^7 term at 0.05) or worse.
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> start(-3.5, 3.5), step(-0.05, 0.05);
  double worst_single = 0.0, worst_walk = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = start(rng), h = step(rng);
    double s = std::sin(x), c = std::cos(x);
    advanceSinCos(h, s, c);
    worst_single = std::max({worst_single, std::abs(s - std::sin(x + h)), std::abs(c - std::cos(x + h))});
  }
  for (int walk = 0; walk < 200; ++walk) {
    double x = start(rng), s = std::sin(x), c = std::cos(x);
    for (int k = 0; k < 256; ++k) {
      const double h = step(rng);
      advanceSinCos(h, s, c);
      x += h;
    }
    worst_walk = std::max({worst_walk, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst_single, 4e-16);
  EXPECT_LT(worst_walk, 2e-14);
}

}  // namespace
}  // namespace kinelab::test

namespace kinelab::test {
namespace {

TEST(FastTrig, Atan2MatchesTheCLibrary) {
  // Results lie in [-pi, pi]: 1e-15 absolute is a few ulp of pi; a wrong coefficient or quadrant
  // shows as 1e-8 or worse.
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  double worst = 0.0;
  for (int i = 0; i < 500000; ++i) {
    const double y = coordinate(rng), x = coordinate(rng);
    worst = std::max(worst, std::abs(atan2Fast(y, x) - std::atan2(y, x)));
    const double t = std::ldexp(coordinate(rng), static_cast<int>(i % 40) - 20);  // across magnitudes
    worst = std::max(worst, std::abs(atan2Fast(t, 1.0) - std::atan(t)) / std::max(1.0, std::abs(std::atan(t))));
    worst = std::max(worst, std::abs(atan2Fast(1.0, t) - std::atan2(1.0, t)));
  }
  EXPECT_LT(worst, 1e-15);
  for (const double y : {-1.0, -0.0, 0.0, 1.0})
    for (const double x : {-1.0, -0.0, 0.0, 1.0}) EXPECT_EQ(atan2Fast(y, x), std::atan2(y, x)) << y << ", " << x;
  EXPECT_TRUE(std::isnan(atan2Fast(std::nan(""), 1.0)));
}

TEST(Angles, WrapToPiIsExactInTheCommonCaseAndCloseElsewhere) {
  EXPECT_EQ(wrapToPi(1.0), 1.0);
  EXPECT_EQ(wrapToPi(kPi), kPi);
  EXPECT_NEAR(wrapToPi(-kPi), kPi, 1e-15);
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> angle(-1000.0, 1000.0);
  for (int i = 0; i < 100000; ++i) {
    const double a = angle(rng);
    const double w = wrapToPi(a);
    ASSERT_GT(w, -kPi);
    ASSERT_LE(w, kPi);
    ASSERT_NEAR(w, std::remainder(a, 2 * kPi), 1e-12) << a;
  }
}

}  // namespace
}  // namespace kinelab::test
