// Closed-form SCARA inverse kinematics: all solutions, limits flagged, honest failures.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "scara_ik.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

ScaraGeometry geometryOf(const Robot& robot) {
  std::string why;
  const auto g = ScaraGeometry::fromRobot(robot, &why);
  EXPECT_TRUE(g.has_value()) << why;
  return g.value_or(ScaraGeometry{});
}

TEST(ScaraIk, GeometryOfTheSeedScara) {
  const ScaraGeometry g = geometryOf(loadRobot("seed-scara"));
  EXPECT_NEAR(g.a1, 0.5, 1e-15);
  EXPECT_NEAR(g.a2, 0.5, 1e-15);
  EXPECT_NEAR(g.home1, 0.0, 1e-15);
  EXPECT_NEAR(g.z_home, 0.0, 1e-15);
}

TEST(ScaraIk, RoundTripOnRandomConfigurationsFindsTheOriginalAmongAllSolutions) {
  // The same check on three descriptions of the seed SCARA: the solver reads geometry off any.
  for (const Robot& robot :
       {loadRobot("seed-scara"), loadRobotFile(dataFile("seed-scara-ets.yaml")),
        loadRobotFile(dataFile("seed-scara-screws.yaml")), loadRobotFile(dataFile("scara-modified-dh.yaml"))}) {
    SCOPED_TRACE(robot.name());
    const ScaraGeometry g = geometryOf(robot);
    std::mt19937_64 rng(41);
    for (int sample = 0; sample < 2000; ++sample) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      const Eigen::Isometry3d pose = forwardKinematics(robot, q);
      const ScaraIkResult result = solveScaraIk(robot, g, {pose.translation(), toolHeading(pose.linear())});
      ASSERT_EQ(result.status, IkStatus::Solved) << result.reason;
      bool found = false;
      for (int k = 0; k < result.count; ++k) {
        const Eigen::VectorXd qs = result.solutions[k].q;
        // Every solution, inside the limits or not, reproduces the pose.
        ASSERT_TRUE(matricesNear(forwardKinematics(robot, qs).matrix(), pose.matrix(), 1e-9)) << "solution " << k;
        if ((qs - q).cwiseAbs().maxCoeff() < 1e-7) found = true;
      }
      ASSERT_TRUE(found) << "q = " << q.transpose();
    }
  }
}

TEST(ScaraIk, ReturnsBothElbowsAndMarksTheOneOutsideTheLimits) {
  const Robot robot = loadRobot("seed-scara");
  const ScaraIkResult result = solveScaraIk(robot, geometryOf(robot), {Eigen::Vector3d(0.6, 0.5, 0.5), 0.0});
  ASSERT_EQ(result.status, IkStatus::Solved);
  ASSERT_EQ(result.count, 2);
  // P0 of the seed path: q2 < 0 is inside [-90, 45] deg, the mirror elbow needs q2 > 45 deg.
  EXPECT_TRUE(result.solutions[0].within_limits);
  EXPECT_EQ(result.solutions[0].elbow, Elbow::Negative);
  EXPECT_FALSE(result.solutions[1].within_limits);
  EXPECT_EQ(result.solutions[1].violated_joints, 1u << 1);
  EXPECT_NEAR(result.solutions[0].q[1], -result.solutions[1].q[1], 1e-12);
}

TEST(ScaraIk, EverySeedWaypointIsReachableOnTheNegativeElbow) {
  // ERRATA, "the seed robot": every waypoint is reachable within the limits on the q2 < 0 branch.
  const Robot robot = loadRobot("seed-scara");
  const ScaraGeometry g = geometryOf(robot);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.6, 0.5, 0.5), Eigen::Vector3d(0.7, 0.5, 0.6), Eigen::Vector3d(0.7, 0.4, 0.7),
        Eigen::Vector3d(0.85, 0.35, 0.8), Eigen::Vector3d(0.85, 0.15, 0.9)}) {
    const ScaraIkResult result = solveScaraIk(robot, g, {p, std::nullopt});
    ASSERT_EQ(result.status, IkStatus::Solved) << p.transpose();
    EXPECT_EQ(result.solutions[0].elbow, Elbow::Negative);
    EXPECT_LT(result.solutions[0].q[1], 0.0);
    EXPECT_NEAR(result.solutions[0].q[2], p.z(), 1e-15);  // z = d0 + d3, d0 = 0
  }
}

TEST(ScaraIk, TooFarTooCloseAndZOutOfRangeAreFailuresWithReasons) {
  const Robot robot = loadRobot("seed-scara");
  const ScaraGeometry g = geometryOf(robot);
  const ScaraIkResult far = solveScaraIk(robot, g, {Eigen::Vector3d(1.2, 0.3, 0.5), std::nullopt});
  EXPECT_EQ(far.status, IkStatus::OutOfReach);
  EXPECT_EQ(far.count, 0);
  EXPECT_NE(far.reason.find("too far"), std::string::npos) << far.reason;
  EXPECT_NE(far.reason.find("a1 + a2 = 1"), std::string::npos) << far.reason;

  const Robot uneven = loadRobotFile(dataFile("scara-modified-dh.yaml"));  // a1 = 0.4, a2 = 0.3
  const ScaraIkResult close = solveScaraIk(uneven, geometryOf(uneven), {Eigen::Vector3d(0.05, 0.0, 0.3), std::nullopt});
  EXPECT_EQ(close.status, IkStatus::OutOfReach);
  EXPECT_NE(close.reason.find("too close"), std::string::npos) << close.reason;

  const ScaraIkResult high = solveScaraIk(robot, g, {Eigen::Vector3d(0.6, 0.5, 1.3), std::nullopt});
  EXPECT_EQ(high.status, IkStatus::OutsideJointLimits);
  EXPECT_NE(high.reason.find("d3 = 1.3 m outside [0.25, 1] m"), std::string::npos) << high.reason;
  EXPECT_GT(high.count, 0);
  for (int k = 0; k < high.count; ++k) EXPECT_FALSE(high.solutions[k].within_limits);

  // Reachable in the plane but only with q1 beyond +-90 deg: behind the robot.
  const ScaraIkResult behind = solveScaraIk(robot, g, {Eigen::Vector3d(-0.6, -0.3, 0.5), std::nullopt});
  EXPECT_EQ(behind.status, IkStatus::OutsideJointLimits);
  EXPECT_NE(behind.reason.find("q1 ="), std::string::npos) << behind.reason;
}

TEST(ScaraIk, WrapsTheToolAngleIntoTheLimitsAndListsEveryWrapping) {
  const Robot robot = loadRobot("seed-scara");
  const ScaraGeometry g = geometryOf(robot);
  // phi = q1 + q2 + q4 with q4 = +-180 deg: both ends of [-180, 180] deg are solutions.
  const Eigen::Vector4d q(0.2, -0.6, 0.5, kPi);
  const Eigen::Isometry3d pose = forwardKinematics(robot, q);
  const ScaraIkResult result = solveScaraIk(robot, g, {pose.translation(), toolHeading(pose.linear()) + 4 * kPi});
  ASSERT_EQ(result.status, IkStatus::Solved);
  int within = 0;
  for (int k = 0; k < result.count; ++k) {
    if (!result.solutions[k].within_limits || result.solutions[k].elbow != Elbow::Negative) continue;
    ++within;
    EXPECT_NEAR(std::abs(result.solutions[k].q[3]), kPi, 1e-9);
  }
  EXPECT_EQ(within, 2);
}

TEST(ScaraIk, StretchedArmHasOneElbowAndNonFiniteTargetsAreRejected) {
  const Robot robot = loadRobot("seed-scara");
  const ScaraGeometry g = geometryOf(robot);
  const ScaraIkResult stretched = solveScaraIk(robot, g, {Eigen::Vector3d(1.0, 0.0, 0.5), std::nullopt});
  ASSERT_EQ(stretched.status, IkStatus::Solved);
  EXPECT_EQ(stretched.count, 1);
  EXPECT_NEAR(stretched.solutions[0].q[1], 0.0, 1e-12);
  const ScaraIkResult nan = solveScaraIk(robot, g, {Eigen::Vector3d(std::nan(""), 0.0, 0.5), std::nullopt});
  EXPECT_NE(nan.status, IkStatus::Solved);
  EXPECT_NE(nan.reason.find("non-finite"), std::string::npos);
}

TEST(ScaraIk, NonScaraRobotsAreRefusedWithAReason) {
  std::string why;
  EXPECT_FALSE(ScaraGeometry::fromRobot(loadRobot("puma560"), &why).has_value());
  EXPECT_NE(why.find("not SCARA-shaped"), std::string::npos) << why;
  EXPECT_FALSE(ScaraGeometry::fromRobot(loadRobot("planar-2r"), &why).has_value());
}

}  // namespace
}  // namespace kinelab::test
