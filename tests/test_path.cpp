// Paths and timing laws: boundary conditions exact, velocities equal to finite differences, the
// seed's path as the report's code builds it, and degenerate input rejected with a reason.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "path.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

class TimingLaws : public ::testing::TestWithParam<TimingLaw> {};

TEST_P(TimingLaws, HitTheirBoundaryConditionsExactly) {
  const TimingLaw law = GetParam();
  const double T = 7.5;
  const TimingSample start = evaluateTiming(law, 0.0, T), end = evaluateTiming(law, T, T);
  EXPECT_EQ(start.s, 0.0);
  EXPECT_EQ(end.s, 1.0);
  if (law != TimingLaw::Linear) {  // rest to rest
    EXPECT_EQ(start.s_dot, 0.0);
    EXPECT_NEAR(end.s_dot, 0.0, 1e-15);
  }
  if (law == TimingLaw::Quintic) {
    EXPECT_EQ(start.s_ddot, 0.0);
    EXPECT_NEAR(end.s_ddot, 0.0, 1e-15);
  }
}

TEST_P(TimingLaws, VelocityAndAccelerationMatchFiniteDifferences) {
  // Central differences, h = 1e-5 s: truncation ~h^2 |s'''| ~ 1e-10 here; 1e-7 leaves room for
  // rounding (eps / h ~ 2e-11) and is far below any wrong coefficient.
  const TimingLaw law = GetParam();
  const double T = 3.0, h = 1e-5;
  for (double t = 0.1; t < T - 0.05; t += 0.0737) {
    if (law == TimingLaw::Trapezoidal && (std::abs(t - 0.75) < 2 * h || std::abs(t - 2.25) < 2 * h))
      continue;  // kinks of s''
    const TimingSample at = evaluateTiming(law, t, T);
    const TimingSample plus = evaluateTiming(law, t + h, T), minus = evaluateTiming(law, t - h, T);
    EXPECT_NEAR(at.s_dot, (plus.s - minus.s) / (2 * h), 1e-7) << t;
    EXPECT_NEAR(at.s_ddot, (plus.s_dot - minus.s_dot) / (2 * h), 1e-5) << t;
  }
}

INSTANTIATE_TEST_SUITE_P(All, TimingLaws,
                         ::testing::Values(TimingLaw::Linear, TimingLaw::Trapezoidal, TimingLaw::Cubic,
                                           TimingLaw::Quintic));

Path seedPath() {
  const Eigen::Vector3d P0(0.6, 0.5, 0.5), P1(0.7, 0.5, 0.6), P2(0.7, 0.4, 0.7), P3(0.85, 0.35, 0.8),
      P4(0.85, 0.15, 0.9);
  return Path({makeLine(P0, P1, 10, TimingLaw::Linear), makeLine(P1, P2, 10, TimingLaw::Linear),
               makeLine(P2, P3, 10, TimingLaw::Linear),
               makeSemicircle(P3, P4, Eigen::Vector3d::UnitZ(), false, 10, TimingLaw::Linear)});
}

TEST(Path, SeedPathIsTheReportsCode) {
  const Path path = seedPath();
  EXPECT_DOUBLE_EQ(path.duration(), 40.0);
  EXPECT_TRUE(matricesNear(path.sample(0).position, Eigen::Vector3d(0.6, 0.5, 0.5), 1e-15));
  EXPECT_TRUE(matricesNear(path.sample(10).position, Eigen::Vector3d(0.7, 0.5, 0.6), 1e-15));
  EXPECT_TRUE(matricesNear(path.sample(40).position, Eigen::Vector3d(0.85, 0.15, 0.9), 1e-15));
  // The seed's circular_trajectory: theta from pi/2 to -pi/2 about (0.85, 0.25), radius 0.1 (the
  // code's planar radius, ERRATA 15), z linear: halfway it passes (0.95, 0.25, 0.85).
  EXPECT_TRUE(matricesNear(path.sample(35).position, Eigen::Vector3d(0.95, 0.25, 0.85), 1e-15));
  for (double t = 30; t <= 40; t += 0.5) {
    const double tau = (t - 30) / 10, theta = kPi / 2 + tau * (-kPi / 2 - kPi / 2);
    const Eigen::Vector3d seed(0.85 + 0.1 * std::cos(theta), 0.25 + 0.1 * std::sin(theta), 0.8 + tau * 0.1);
    EXPECT_TRUE(matricesNear(path.sample(t).position, seed, 1e-15)) << t;
  }
}

TEST(Path, VelocityAndAccelerationMatchFiniteDifferencesOnEverySegmentKind) {
  const Eigen::Vector3d a(0.5, 0.1, 0.3), b(0.6, 0.3, 0.35), c(0.4, 0.5, 0.2);
  const Path path({makeLine(a, b, 2, TimingLaw::Quintic),
                   makeArcThroughPoints(b, c, a + Eigen::Vector3d(0, 0, 0.3), 3, TimingLaw::Cubic)});
  const double h = 1e-5;
  for (double t = 0.05; t < path.duration() - 0.05; t += 0.0913) {
    if (std::abs(t - 2.0) < 2 * h) continue;
    const PathSample at = path.sample(t), plus = path.sample(t + h), minus = path.sample(t - h);
    EXPECT_TRUE(matricesNear(at.velocity, ((plus.position - minus.position) / (2 * h)).eval(), 1e-8)) << t;
    EXPECT_TRUE(matricesNear(at.acceleration, ((plus.velocity - minus.velocity) / (2 * h)).eval(), 1e-6)) << t;
  }
}

TEST(Path, ArcThroughThreePointsPassesThemAndCentreArcEndsWhereItShould) {
  const Eigen::Vector3d a(1, 0, 0.2), b(0, 1, 0.2), c(-1, 0, 0.2);
  const PathSegment arc = makeArcThroughPoints(a, b, c, 1, TimingLaw::Linear);
  EXPECT_TRUE(matricesNear(arc.centre, Eigen::Vector3d(0, 0, 0.2), 1e-15));
  EXPECT_NEAR(arc.angle, kPi, 1e-15);
  EXPECT_TRUE(matricesNear(segmentPoint(arc, 0.5).p, b, 1e-15));
  EXPECT_TRUE(matricesNear(arc.end, c, 1e-15));
  const PathSegment quarter =
      makeCentreArc(a, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitZ(), kPi / 2, 1, TimingLaw::Linear);
  EXPECT_TRUE(matricesNear(quarter.end, Eigen::Vector3d(0, 1, 0.2), 1e-15));
}

TEST(Path, OrientationTurnsWholeTurnsWhenAsked) {
  PathSegment s = makeLine(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), 4, TimingLaw::Linear);
  s.has_orientation = true;
  s.rotation_angle = 2 * kPi;
  const Path path({s});
  EXPECT_TRUE(
      matricesNear(path.sample(2).rotation, Eigen::Matrix3d(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ())), 1e-15));
  EXPECT_TRUE(matricesNear(path.sample(1).angular_velocity, Eigen::Vector3d(0, 0, 2 * kPi / 4), 1e-15));
}

TEST(Path, DegenerateInputIsRejectedWithAReason) {
  const Eigen::Vector3d a(0.5, 0, 0), b(0.6, 0, 0);
  auto message = [](auto&& build) { return invalidArgumentMessage(build); };
  EXPECT_EQ(message([&] { makeLine(a, a, 1, TimingLaw::Linear); }),
            "zero-length line segment (start and end coincide)");
  EXPECT_EQ(message([&] { makeLine(a, b, 0, TimingLaw::Linear); }),
            "segment duration must lie in (0, 3600] s, got 0 s");
  EXPECT_EQ(message([&] { makeArcThroughPoints(a, b, Eigen::Vector3d(0.7, 0, 0), 1, TimingLaw::Linear); }),
            "the three arc points are collinear or coincide: no unique circle through them");
  EXPECT_EQ(message([&] {
              makeSemicircle(a, a + Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::UnitZ(), true, 1, TimingLaw::Linear);
            }),
            "semicircle radius is 0 (its end points coincide in the plane)");
  EXPECT_EQ(message([&] { makeCentreArc(a, a, Eigen::Vector3d::UnitZ(), 1.0, 1, TimingLaw::Linear); }),
            "arc radius is 0 (the start lies on the axis)");
  EXPECT_EQ(message([&] { makeCentreArc(a, b, Eigen::Vector3d::Zero(), 1.0, 1, TimingLaw::Linear); }),
            "arc axis is the zero vector");
  EXPECT_EQ(message([&] { makeLine(a, Eigen::Vector3d(std::nan(""), 0, 0), 1, TimingLaw::Linear); }),
            "line end has a non-finite coordinate");
  EXPECT_NE(message([&] {
              Path({makeLine(a, b, 1, TimingLaw::Linear), makeLine(a, b, 1, TimingLaw::Linear)});
            }).find("segment 2 starts at"),
            std::string::npos);
}

}  // namespace
}  // namespace kinelab::test

#include "path_feasibility.hpp"
#include "robot_library.hpp"

namespace kinelab::test {
namespace {

TEST(PathFeasibility, SeedPathIsFeasibleOnTheNegativeElbowThroughout) {
  const PathFeasibility f = checkPathFeasibility(loadRobot("seed-scara"), seedPath(), 0.1);
  EXPECT_TRUE(f.feasible());
  EXPECT_EQ(f.samples.size(), 401u);
  for (const FeasibilitySample& s : f.samples) ASSERT_TRUE(s.elbows & 1u) << s.t;
}

TEST(PathFeasibility, ReportsTheFirstInfeasibleTimeAndTheStretch) {
  // A line that climbs past d3's upper limit (1 m) after 60 % of its 10 s.
  const Path path({makeLine(Eigen::Vector3d(0.6, 0.5, 0.4), Eigen::Vector3d(0.6, 0.5, 1.4), 10, TimingLaw::Linear)});
  const PathFeasibility f = checkPathFeasibility(loadRobot("seed-scara"), path, 0.5);
  EXPECT_FALSE(f.feasible());
  EXPECT_DOUBLE_EQ(f.first_infeasible_time, 6.5);
  ASSERT_EQ(f.infeasible_stretches.size(), 1u);
  EXPECT_DOUBLE_EQ(f.infeasible_stretches[0].second, 10.0);
  EXPECT_NE(f.samples.back().reason.find("d3 = 1.4 m outside [0.25, 1] m"), std::string::npos)
      << f.samples.back().reason;
  // A six-joint arm through the numerical solver: out of reach is infeasible too.
  const Path far({makeLine(Eigen::Vector3d(0.5, 0.1, 0.2), Eigen::Vector3d(1.5, 0.1, 0.2), 2, TimingLaw::Cubic)});
  const PathFeasibility puma = checkPathFeasibility(loadRobot("puma560"), far, 0.5);
  EXPECT_FALSE(puma.feasible());
  EXPECT_GT(puma.first_infeasible_time, 0.0);
  EXPECT_THROW(checkPathFeasibility(loadRobot("puma560"), far, 0.0), std::invalid_argument);
  // A superseded check stops at its next sample: the app's worker sets the flag for a newer edit.
  CancelFlag cancel{true};
  EXPECT_THROW(checkPathFeasibility(loadRobot("puma560"), far, 0.5, &cancel), Cancelled);
}

TEST(Path, AFullCircleClosesAfterWholeTurnsWithTheRadiusOfItsStart) {
  const Eigen::Vector3d centre(0.4, 0.1, 0.3), axis(0.0, 1.0, 1.0);
  const Eigen::Vector3d start = centre + Eigen::Vector3d(0.25, 0.0, 0.0);  // in the plane: x is normal to the axis
  for (const double turns : {1.0, 2.0, 3.0}) {
    const PathSegment circle = makeCircle(start, centre, axis, turns, 10.0, TimingLaw::Quintic);
    EXPECT_TRUE(matricesNear(circle.end, start, 1e-12)) << turns;  // closed
    EXPECT_NEAR(circle.angle, 2.0 * kPi * turns, 1e-15);
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
      const Eigen::Vector3d p = segmentPoint(circle, u).p;
      EXPECT_NEAR((p - centre).norm(), 0.25, 1e-12) << u;                 // the radius is the start's distance
      EXPECT_NEAR((p - centre).dot(axis.normalized()), 0.0, 1e-12) << u;  // in the plane
    }
  }
  // Half a turn ends across the centre; a quarter turn a right angle on, right-handed about the axis.
  EXPECT_TRUE(
      matricesNear(makeCircle(start, centre, axis, 0.5, 1.0, TimingLaw::Linear).end, centre - (start - centre), 1e-12));
  const Eigen::Vector3d quarter = centre + 0.25 * axis.normalized().cross(Eigen::Vector3d::UnitX());
  EXPECT_TRUE(matricesNear(makeCircle(start, centre, axis, 0.25, 1.0, TimingLaw::Linear).end, quarter, 1e-12));
}

TEST(Path, AFullCircleRefusesAStartOffItsPlaneOrOnItsCentre) {
  const Eigen::Vector3d centre(0.4, 0.1, 0.3), z = Eigen::Vector3d::UnitZ();
  EXPECT_CONTAINS(invalidArgumentMessage(
                      [&] { makeCircle(centre + Eigen::Vector3d(0.2, 0, 0.05), centre, z, 1, 1, TimingLaw::Linear); }),
                  "the circle's start lies 0.05 m off the plane through its centre");
  EXPECT_CONTAINS(invalidArgumentMessage([&] { makeCircle(centre, centre, z, 1, 1, TimingLaw::Linear); }),
                  "arc radius is 0");
  EXPECT_CONTAINS(invalidArgumentMessage(
                      [&] { makeCircle(centre + Eigen::Vector3d(0.2, 0, 0), centre, z, 0, 1, TimingLaw::Linear); }),
                  "a circle's turns must lie in (0, 100]");
  EXPECT_CONTAINS(invalidArgumentMessage([&] {
                    makeCircle(centre + Eigen::Vector3d(0.2, 0, 0), centre, Eigen::Vector3d::Zero(), 1, 1,
                               TimingLaw::Linear);
                  }),
                  "arc axis is the zero vector");
}

}  // namespace
}  // namespace kinelab::test
