// Why a path is out of reach: the annulus of an arm with parallel axes against the textbook's
// |a1 - a2| <= r <= a1 + a2 and against sampled configurations, and the explanation naming the
// waypoint (by its radius or height) or the segment that leaves the reach between reachable ones.
#include <gtest/gtest.h>

#include <random>

#include "forward_kinematics.hpp"
#include "path_feasibility.hpp"
#include "radial_reach.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

/// `robot` with D-H row `row`'s a changed (an edit in the Robot panel).
Robot withLinkLength(const Robot& robot, int row, double a) {
  DhTable table = *robot.dh();
  table.rows[static_cast<std::size_t>(row)].a = a;
  Robot::Info info{robot.name(), robot.source(), robot.base(), robot.tool(), {}};
  return Robot::fromDh(info, robot.joints(), table);
}

/// The check found the path out of reach, blamed waypoint P<waypoint> (-1: a segment) and says `words`.
void expectExplained(const PathFeasibility& f, int waypoint, const std::string& words) {
  ASSERT_TRUE(f.problem) << "the path was found feasible";
  EXPECT_EQ(f.problem->waypoint, waypoint) << f.problem->message;
  EXPECT_CONTAINS(f.problem->message, words);
}

TEST(RadialReach, IsTheTextbookAnnulusAndHoldsEverySampledConfiguration) {
  const Robot scara = withLinkLength(loadRobot("seed-scara"), 1, 0.3);
  const std::optional<RadialReach> reach = radialReach(scara);
  ASSERT_TRUE(reach);
  EXPECT_NEAR(reach->outer, 0.8, 1e-12);    // a1 + a2
  EXPECT_NEAR(reach->inner, 0.2, 1e-12);    // |a1 - a2|
  EXPECT_NEAR(reach->lowest, 0.25, 1e-12);  // d3's limits: the tool rises with d3
  EXPECT_NEAR(reach->highest, 1.0, 1e-12);
  EXPECT_TRUE(matricesNear(reach->axis.cwiseAbs(), Eigen::Vector3d::UnitZ(), 1e-12));
  std::mt19937 random(7);
  double widest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i) {
      const Joint& j = scara.joints()[i];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(random);
    }
    const Eigen::Vector3d p = forwardKinematics(scara, q).translation();
    ASSERT_LE(reach->radius(p), reach->outer + 1e-12) << q.transpose();
    ASSERT_GE(reach->radius(p), reach->inner - 1e-12) << q.transpose();
    ASSERT_GE(reach->height(p), reach->lowest - 1e-12);
    ASSERT_LE(reach->height(p), reach->highest + 1e-12);
    widest = std::max(widest, reach->radius(p));
  }
  EXPECT_GT(widest, 0.79) << "the outer radius is reached (q2 near 0)";
  const std::optional<RadialReach> planar = radialReach(loadRobot("planar-2r"));
  ASSERT_TRUE(planar);
  EXPECT_NEAR(planar->outer, 2.0, 1e-12);
  EXPECT_NEAR(planar->inner, 0.0, 1e-12);
  EXPECT_NEAR(planar->highest - planar->lowest, 0.0, 1e-12) << "no prismatic joint: one plane";
  EXPECT_FALSE(radialReach(loadRobot("puma560"))) << "the Puma's axes are not parallel";
  EXPECT_FALSE(radialReach(loadRobot("stanford")));
}

PathFeasibility checkScene(const AuthoredScene& scene, const Robot& robot) {
  return checkPathFeasibility(robot, scene.motion->path, 0.1);
}

TEST(PathReach, AWaypointBeyondTheRadiusIsNamedWithBothDistances) {
  // The lesson's edit: a2 = 0.3 on the seed SCARA; P1 = (0.7, 0.5) is 0.8602 m from the axis.
  const AuthoredScene seed = loadScene("seed-inverse-ik-start");
  const PathFeasibility f = checkScene(seed, withLinkLength(seed.robot, 1, 0.3));
  ASSERT_TRUE(f.problem);
  EXPECT_EQ(f.problem->waypoint, 1);
  EXPECT_EQ(f.problem->segment, 0);
  EXPECT_DOUBLE_EQ(f.problem->time, f.first_infeasible_time);
  EXPECT_EQ(f.problem->message,
            "P1 is 0.8602 m from joint 1's axis; the arm reaches 0.8 m (the path is out of reach from t = 2.5 s, on "
            "the line P0 -> P1)");
  // The textbook's inner circle: a2 = 0.1 leaves a hole of radius |a1 - a2| = 0.4 m round the axis.
  const Path inwards({makeLine(Eigen::Vector3d(0.59, 0, 0.5), Eigen::Vector3d(0.1, 0.1, 0.5), 4, TimingLaw::Linear)});
  const PathFeasibility hole = checkPathFeasibility(withLinkLength(seed.robot, 1, 0.1), inwards, 0.1);
  expectExplained(hole, 1, "P1 is 0.1414 m from joint 1's axis; the arm comes no closer than 0.4 m");
  EXPECT_FALSE(checkScene(seed, seed.robot).problem) << "the seed's own path is feasible";
}

TEST(PathReach, HeightsAndPlanesAreNamedToo) {
  // A line that climbs past d3's upper limit (1 m).
  const Path climb({makeLine(Eigen::Vector3d(0.6, 0.5, 0.4), Eigen::Vector3d(0.6, 0.5, 1.4), 10, TimingLaw::Linear)});
  const PathFeasibility f = checkPathFeasibility(loadRobot("seed-scara"), climb, 0.5);
  expectExplained(f, 1, "P1 is at 1.4 m along joint 1's axis; the tool reaches heights 0.25 m to 1 m");
  // The planar arm moves in z = 0 only.
  const Path lifted({makeLine(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0.5, 0.1), 2, TimingLaw::Linear)});
  const PathFeasibility planar = checkPathFeasibility(loadRobot("planar-2r"), lifted, 0.5);
  expectExplained(planar, 1, "P1 lies 0.1 m off the plane the arm moves in");
}

TEST(PathReach, ASegmentLeavingTheReachBetweenReachableWaypointsIsNamed) {
  // A line past the seed's core, where q2 >= -90 deg keeps the tool 0.7071 m from the axis: both
  // ends are reachable, its middle (0.6, 0) is not, within the joint limits only.
  const Path past({makeLine(Eigen::Vector3d(0.6, 0.6, 0.5), Eigen::Vector3d(0.6, -0.6, 0.5), 10, TimingLaw::Linear)});
  const PathFeasibility f = checkPathFeasibility(loadRobot("seed-scara"), past, 0.1);
  expectExplained(f, -1, "the line P0 -> P1 leaves the reach between reachable waypoints at t = ");
  EXPECT_CONTAINS(f.problem->message,
                  f.samples[static_cast<std::size_t>(std::lround(f.first_infeasible_time / 0.1))].reason);
  // The scene whose line ends past q1's limit: the waypoint is named, not the segment.
  const AuthoredScene core = loadScene("infeasible-line");
  const PathFeasibility line = checkScene(core, core.robot);
  expectExplained(line, 1, "P1 is out of reach: every solution violates a joint limit");
  // A six-joint arm: the IK's reason, at the waypoint out of reach.
  const Path far({makeLine(Eigen::Vector3d(0.5, 0.1, 0.2), Eigen::Vector3d(1.5, 0.1, 0.2), 2, TimingLaw::Cubic)});
  const PathFeasibility puma = checkPathFeasibility(loadRobot("puma560"), far, 0.5);
  expectExplained(puma, 1, "P1 is out of reach: ");
}

}  // namespace
}  // namespace kinelab::test
