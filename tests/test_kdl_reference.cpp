// Forward kinematics and geometric Jacobians against Orocos KDL on every preset.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "kdl_reference.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

// Both libraries multiply ~10 double-precision transforms of unit-scale entries: rounding leaves
// ~1e-15. 1e-10 is far above that yet far below any modelling slip (a wrong sign or offset is >1e-3).
constexpr double kTolerance = 1e-10;
constexpr int kSamples = 1000;

void compareWithKdl(const Robot& robot, const KDL::Chain& chain, std::uint64_t seed) {
  ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(robot.dof()));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::JntArray q_kdl(robot.dof());
  KDL::Jacobian J_kdl(robot.dof());
  std::mt19937_64 rng(seed);
  for (int sample = 0; sample < kSamples; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    q_kdl.data = q;
    KDL::Frame pose_kdl;
    ASSERT_GE(fk.JntToCart(q_kdl, pose_kdl), 0);
    ASSERT_GE(jac.JntToJac(q_kdl, J_kdl), 0);
    const Eigen::Isometry3d pose = forwardKinematics(robot, q);
    ASSERT_TRUE(matricesNear(pose.matrix(), toEigen(pose_kdl).matrix(), kTolerance))
        << robot.name() << " q = " << q.transpose();
    // KDL's Jacobian: (linear velocity of the end point; angular velocity), base frame, as ours.
    const Eigen::MatrixXd J_ref = J_kdl.data;
    ASSERT_TRUE(matricesNear(geometricJacobian(robot, q), J_ref, kTolerance))
        << robot.name() << " q = " << q.transpose();
  }
}

class KdlReference : public ::testing::TestWithParam<const char*> {};

TEST_P(KdlReference, ForwardKinematicsAndJacobianMatchKdlBuiltFromTheDhTable) {
  const Robot robot = loadRobot(GetParam());
  compareWithKdl(robot, kdlChainFromDh(robot), 42);
}

TEST_P(KdlReference, ForwardKinematicsAndJacobianMatchKdlBuiltFromTheElementaryTransforms) {
  const Robot robot = loadRobot(GetParam());
  compareWithKdl(robot, kdlChainFromEts(robot), 7);
}

INSTANTIATE_TEST_SUITE_P(Presets, KdlReference, ::testing::ValuesIn(kPresets));

TEST(KdlReference, DhRobotWithJointOffsetsAndABaseMatchesKdl) {
  const Robot robot = loadRobotFile(dataFile("scara-modified-dh.yaml"));
  compareWithKdl(robot, kdlChainFromDh(robot), 9);
  compareWithKdl(robot, kdlChainFromEts(robot), 10);
}

TEST(KdlReference, RobotsGivenAsElementaryTransformsOrScrewsMatchKdl) {
  for (const char* file : {"seed-scara-ets.yaml", "seed-scara-screws.yaml", "offset-arm-ets.yaml"}) {
    SCOPED_TRACE(file);
    const Robot robot = loadRobotFile(dataFile(file));
    compareWithKdl(robot, kdlChainFromEts(robot), 3);
  }
}

}  // namespace
}  // namespace kinelab::test
