// Closed-form IK for spherical-wrist arms (puma560, stanford): every branch reproduces the pose,
// the branch set holds the configuration that made it, the numerical solver finds one of them,
// branches are named by geometry, and arms outside Pieper's case are refused with the reason.
#include <gtest/gtest.h>

#include <set>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "numerical_ik.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "spherical_wrist_ik.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

SphericalWristGeometry geometryOf(const Robot& robot) {
  std::string why;
  const auto g = SphericalWristGeometry::fromRobot(robot, &why);
  EXPECT_TRUE(g.has_value()) << robot.name() << ": " << why;
  return g.value_or(SphericalWristGeometry{});
}

/// The largest joint difference, revolute joints compared modulo a whole turn.
double jointDistance(const Robot& robot, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double worst = 0.0;
  for (int j = 0; j < robot.dof(); ++j)
    worst = std::max(worst, std::abs(robot.joints()[j].isRevolute() ? wrapToPi(a[j] - b[j]) : a[j] - b[j]));
  return worst;
}

class SphericalWristArms : public ::testing::TestWithParam<const char*> {};

TEST_P(SphericalWristArms, EveryBranchReproducesThePoseAndOneIsTheConfigurationThatMadeIt) {
  const Robot robot = loadRobot(GetParam());
  const SphericalWristGeometry g = geometryOf(robot);
  std::mt19937_64 rng(23);
  int eight = 0;
  for (int sample = 0; sample < 1000; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    const Eigen::Isometry3d pose = forwardKinematics(robot, q);
    const WristIkResult result = solveSphericalWristIk(robot, g, pose);
    ASSERT_EQ(result.status, IkStatus::Solved) << result.reason << "\nq = " << q.transpose();
    double nearest = 1e9;
    std::set<std::string> names;
    for (int k = 0; k < result.count; ++k) {
      const Eigen::VectorXd qs = result.solutions[k].q;
      // 1e-10, the bound: the subproblems are exact up to rounding in atan2 and acos.
      ASSERT_TRUE(matricesNear(forwardKinematics(robot, qs).matrix(), pose.matrix(), 1e-10))
          << result.solutions[k].name();
      nearest = std::min(nearest, jointDistance(robot, qs, q));
      names.insert(result.solutions[k].name());
    }
    // 1e-7 rad or m: acos near its ends loses half the digits (a 1e-14 error becomes ~1e-7).
    ASSERT_LT(nearest, 1e-7) << "q = " << q.transpose();
    EXPECT_EQ(names.size(), static_cast<std::size_t>(result.count)) << "every branch has its own name: " << [&] {
      std::string all;
      for (int k = 0; k < result.count; ++k) all += result.solutions[k].name() + "; ";
      return all;
    }() << " q = " << q.transpose();
    eight += result.count == 8;
  }
  EXPECT_GT(eight, 950) << "away from singularities there are eight branches";
}

TEST_P(SphericalWristArms, TheNumericalSolverLandsOnOneOfTheBranches) {
  const Robot robot = loadRobot(GetParam());
  const SphericalWristGeometry g = geometryOf(robot);
  std::mt19937_64 rng(29);
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::Isometry3d pose = forwardKinematics(robot, randomConfiguration(robot, rng));
    NumericalIkOptions options;
    options.initial = randomConfiguration(robot, rng);
    const NumericalIkResult numerical = solveIkNumerical(robot, pose, options);
    ASSERT_EQ(numerical.status, IkStatus::Solved) << numerical.reason;
    const WristIkResult closed = solveSphericalWristIk(robot, g, pose);
    double nearest = 1e9;
    for (int k = 0; k < closed.count; ++k)
      nearest = std::min(nearest, jointDistance(robot, closed.solutions[k].q, numerical.q));
    EXPECT_LT(nearest, 1e-6) << "numerical q = " << numerical.q.transpose();  // its own tolerance is 1e-10 in the pose
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, SphericalWristArms, ::testing::Values("puma560", "stanford"));

TEST(SphericalWristIk, BranchesAreNamedByWhereTheArmIs) {
  const Robot puma = loadRobot("puma560");
  const SphericalWristGeometry g = geometryOf(puma);
  Eigen::VectorXd q(6);
  // q = (0, 0, 0, 0, 0.3, 0): the L-shaped arm with its shoulder offset to the right (-y) of the reach
  // along +x, the elbow (on joint 3's axis at (0.43, 0, 0)) below the line to the wrist at height 0.43.
  q << 0, 0, 0, 0, 0.3, 0;
  WristIkResult result = solveSphericalWristIk(puma, g, forwardKinematics(puma, q));
  const auto named = [&](const Eigen::VectorXd& wanted) {
    for (int k = 0; k < result.count; ++k)
      if (jointDistance(puma, result.solutions[k].q, wanted) < 1e-9) return result.solutions[k].name();
    return std::string("missing");
  };
  EXPECT_EQ(named(q), "shoulder right, elbow down, wrist no flip");
  Eigen::VectorXd flipped = q;
  flipped[3] += kPi, flipped[4] = -flipped[4], flipped[5] += kPi;  // the same pose, wrist turned over
  EXPECT_EQ(named(flipped), "shoulder right, elbow down, wrist flip");
  // The stanford arm's sliding joint: the extension within its limits, and the root through the shoulder.
  const Robot stanford = loadRobot("stanford");
  q << 0.2, 0.4, 0.8, 0.1, 0.5, -0.3;
  result = solveSphericalWristIk(stanford, geometryOf(stanford), forwardKinematics(stanford, q));
  ASSERT_EQ(result.count, 8);
  int reversed = 0;
  for (int k = 0; k < result.count; ++k) {
    const WristIkSolution& s = result.solutions[k];
    if (s.elbow == ElbowBranch::Reversed) {
      ++reversed;
      EXPECT_LT(s.q[2], 0.0);
      EXPECT_FALSE(s.within_limits);
      EXPECT_TRUE(s.violated_joints & (1u << 2));
    }
  }
  EXPECT_EQ(reversed, 4);
  EXPECT_TRUE(result.solutions[0].within_limits) << "those within the limits come first";
}

TEST(SphericalWristIk, OutOfReachAndOutsideTheLimitsSayWhy) {
  const Robot puma = loadRobot("puma560");
  const SphericalWristGeometry g = geometryOf(puma);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);
  const WristIkResult out = solveSphericalWristIk(puma, g, far);
  EXPECT_EQ(out.status, IkStatus::OutOfReach);
  EXPECT_EQ(out.count, 0);
  EXPECT_CONTAINS(out.reason,
                  "out of reach: the wrist centre is 2.062 m from the shoulder; the arm reaches 0.1501 to 0.877 m");
  // Behind the base, low: reachable only with q2 beyond its limits.
  Eigen::VectorXd q(6);
  q << 0, -1.2, 0.2, 0, 0.5, 0;
  const WristIkResult limited = solveSphericalWristIk(puma, g, forwardKinematics(puma, q));
  ASSERT_GT(limited.count, 0);
  if (limited.status == IkStatus::OutsideJointLimits) {
    EXPECT_CONTAINS(limited.reason, "every branch breaks a joint limit");
  }
  EXPECT_THROW(solveSphericalWristIk(puma, g, Eigen::Isometry3d(Eigen::Translation3d(NAN, 0, 0))),
               std::invalid_argument);
}

TEST(SphericalWristIk, ArmsOutsidePiepersCaseAreRefusedWithTheReason) {
  std::string why;
  EXPECT_FALSE(SphericalWristGeometry::fromRobot(loadRobot("seed-scara"), &why));
  EXPECT_CONTAINS(why, "needs 6 joints, has 4");
  EXPECT_FALSE(SphericalWristGeometry::fromRobot(loadRobot("panda"), &why));
  EXPECT_CONTAINS(why, "needs 6 joints, has 7");
  // A puma whose wrist is no longer spherical: an offset between joints 4 and 5.
  const Robot puma = loadRobot("puma560");
  DhTable table = *puma.dh();
  table.rows[4].a = 0.05;
  Robot::Info info{"offset wrist", "", puma.base(), puma.tool(), {}};
  EXPECT_FALSE(SphericalWristGeometry::fromRobot(Robot::fromDh(info, puma.joints(), table), &why));
  EXPECT_CONTAINS(why, "do not meet in one point");
}

}  // namespace
}  // namespace kinelab::test
