// The D-H construction read off a table: each row's axes lie as its a and alpha say, its normal
// and its d run are as long as a and d and sit where the frames do, and its sentence names the
// case and the choice (the Puma, the seed SCARA and the Stanford arm, in both conventions).
#include <gtest/gtest.h>

#include "angles.hpp"
#include "dh_construction.hpp"
#include "dh_conversion.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

std::vector<AxisLie> liesOf(const std::vector<DhConstructionStep>& steps) {
  std::vector<AxisLie> out;
  for (const DhConstructionStep& s : steps) out.push_back(s.lie);
  return out;
}

TEST(DhConstruction, EachRowsAxesLieAsItsTableSays) {
  using enum AxisLie;
  const auto steps = [](const char* name) {
    const Robot robot = loadRobot(name);
    return liesOf(dhConstruction(robot, Eigen::VectorXd::Zero(robot.dof())));
  };
  EXPECT_EQ(steps("puma560"), (std::vector{Meeting, Parallel, Skew, Meeting, Meeting, Coinciding}));
  EXPECT_EQ(steps("seed-scara"), (std::vector{Parallel, Parallel, Coinciding, Coinciding}));
  EXPECT_EQ(steps("stanford")[2], Coinciding);  // the slide and joint 4 share one axis
}

// At random configurations, in both conventions: the normal is a long and normal to both axes, d's
// run is d long along its axis, and the last frame is the flange (the pose without the tool).
TEST(DhConstruction, TheNormalAndTheRunsAreTheTablesLengthsWhereItsFramesAre) {
  std::mt19937_64 rng(7);
  for (const char* name : {"puma560", "stanford", "seed-scara", "panda"}) {
    const Robot own = loadRobot(name);
    for (const Robot& robot : {own, withOtherDhConvention(own)}) {
      const bool standard = robot.dh()->convention == DhConvention::Standard;
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomConfiguration(robot, rng);
        const std::vector<DhConstructionStep> steps = dhConstruction(robot, q);
        for (const DhConstructionStep& s : steps) {
          const Eigen::Vector3d normal = s.normal_to - s.normal_from;
          EXPECT_NEAR(normal.norm(), std::abs(s.values.a), 1e-12) << name << " row " << s.row;
          EXPECT_NEAR(normal.dot(s.before.linear().col(2)), 0.0, 1e-12) << name << " row " << s.row;
          EXPECT_NEAR(normal.dot(s.after.linear().col(2)), 0.0, 1e-12) << name << " row " << s.row;
          const Eigen::Vector3d run = s.d_to - s.d_from, along = (standard ? s.before : s.after).linear().col(2);
          EXPECT_NEAR(run.dot(along), s.values.d, 1e-12) << name << " row " << s.row;
          EXPECT_TRUE(matricesNear(s.d_to, standard ? s.normal_from : s.after.translation(), 1e-12));
        }
        const Eigen::Isometry3d flange = forwardKinematics(robot, q) * robot.tool().inverse();
        EXPECT_TRUE(matricesNear(steps.back().after.matrix(), flange.matrix(), 1e-12)) << name;
      }
    }
  }
}

TEST(DhConstruction, TheSentenceNamesTheCaseAndTheChoice) {
  const Robot scara = loadRobot("seed-scara");
  const auto steps = dhConstruction(scara, Eigen::Vector4d(0.3, -0.5, 0.2, 0.1));
  EXPECT_CONTAINS(steps[0].sentence,
                  "z0 and z1 are parallel: the common normal is not unique; this table takes the one d1 = 0 m along z0 "
                  "(through O0), a1 = 0.5 m long");
  EXPECT_CONTAINS(steps[0].sentence, "theta1 = 17.1887°");  // q1 = 0.3 rad
  EXPECT_CONTAINS(steps[2].sentence, "z2 and z3 coincide: any line across them is a common normal");
  EXPECT_CONTAINS(steps[2].sentence, "d3 = 0.2 m runs along z2");
  EXPECT_CONTAINS(steps[3].sentence, "(frame 4 is the flange's; the tool takes the rest)");
  const Robot puma = loadRobot("puma560");
  const auto puma_steps = dhConstruction(puma, Eigen::VectorXd::Zero(6));
  EXPECT_CONTAINS(puma_steps[0].sentence, "z0 and z1 meet: x1 is normal to both");
  EXPECT_CONTAINS(puma_steps[2].sentence,
                  "z2 and z3 are skew: their common normal is unique; x3 runs along it, a3 = 0.0203 m");
  const auto modified = dhConstruction(withOtherDhConvention(puma), Eigen::VectorXd::Zero(6));
  // Craig's rows hold a and alpha of the link before: row 3 joins z2 and z3 by a2, row 4 z3 and z4 by a3
  EXPECT_CONTAINS(modified[2].sentence,
                  "z2 and z3 are parallel: the common normal is not unique; this table takes the "
                  "one through O2, a2 = 0.4318 m long");
  EXPECT_CONTAINS(modified[2].sentence, "and d3 = 0.15005 m runs along z3");
  EXPECT_CONTAINS(modified[3].sentence,
                  "z3 and z4 are skew: their common normal is unique; x3 runs along it, a3 = 0.0203 m");
}

TEST(DhConstruction, ARobotWithoutATableOrAWrongQIsRefused) {
  const Robot puma = loadRobot("puma560");
  EXPECT_THROW(dhConstruction(puma, Eigen::VectorXd::Zero(5)), std::invalid_argument);
  const Robot urdf = loadRobot(std::string(KINELAB_TEST_DATA) + "/ur5-like.urdf");
  EXPECT_THROW(dhConstruction(urdf, Eigen::VectorXd::Zero(6)), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
