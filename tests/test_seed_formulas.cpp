// The seed report's formulas where they are right (ch. 2 forward kinematics, eq. 3.45's position
// Jacobian, ERRATA 7's zero fourth column) at hand-picked configurations.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

constexpr double a1 = 0.5, a2 = 0.5;

struct SeedCase {
  double q1, q2, d3, q4;  // degrees, degrees, metres, degrees
};

const SeedCase kCases[] = {{0, 0, 0.5, 0},      {90, 0, 0.25, 0},      {30, -60, 0.5, 10},
                           {-45, 45, 1.0, 170}, {-90, -90, 0.7, -180}, {12.5, -33.3, 0.61, 77}};

TEST(SeedFormulas, ChapterTwoForwardKinematics) {
  // x = a1 cos q1 + a2 cos(q1 + q2), y = a1 sin q1 + a2 sin(q1 + q2), z = d0 + d3 with d0 = 0 (eqs. 2.2-2.4).
  const Robot robot = loadRobot("seed-scara");
  for (const SeedCase& c : kCases) {
    const double q1 = degToRad(c.q1), q2 = degToRad(c.q2), q4 = degToRad(c.q4);
    const Eigen::Isometry3d T = forwardKinematics(robot, Eigen::Vector4d(q1, q2, c.d3, q4));
    const Eigen::Vector3d expected(a1 * std::cos(q1) + a2 * std::cos(q1 + q2),
                                   a1 * std::sin(q1) + a2 * std::sin(q1 + q2), c.d3);
    EXPECT_TRUE(matricesNear(T.translation(), expected, 1e-15)) << c.q1 << " " << c.q2;
    // ERRATA 1: tool frame Rz(q1 + q2 + q4) Rx(pi) = [[c, s, 0], [s, -c, 0], [0, 0, -1]].
    const double t = q1 + q2 + q4;
    Eigen::Matrix3d R;
    R << std::cos(t), std::sin(t), 0, std::sin(t), -std::cos(t), 0, 0, 0, -1;
    EXPECT_TRUE(matricesNear(T.linear(), R, 1e-15));
  }
}

TEST(SeedFormulas, SeedInitialConfigurationIsTheStretchedArm) {
  const Robot robot = loadRobot("seed-scara");
  const Eigen::Vector3d p = forwardKinematics(robot, Eigen::Vector4d(0, 0, 0.5, 0)).translation();
  EXPECT_TRUE(matricesNear(p, Eigen::Vector3d(1.0, 0.0, 0.5), 1e-15));
  // ERRATA 10: 0.64 m from P0 = (0.6, 0.5, 0.5).
  EXPECT_NEAR((p - Eigen::Vector3d(0.6, 0.5, 0.5)).norm(), 0.6403, 1e-4);
}

TEST(SeedFormulas, PositionJacobianOfEquation345AndAZeroFourthColumn) {
  const Robot robot = loadRobot("seed-scara");
  for (const SeedCase& c : kCases) {
    const double q1 = degToRad(c.q1), q2 = degToRad(c.q2);
    const Matrix6Xd J = geometricJacobian(robot, Eigen::Vector4d(q1, q2, c.d3, degToRad(c.q4)));
    Eigen::Matrix<double, 3, 4> Jp;
    Jp << -(a1 * std::sin(q1) + a2 * std::sin(q1 + q2)), -a2 * std::sin(q1 + q2), 0, 0,  //
        a1 * std::cos(q1) + a2 * std::cos(q1 + q2), a2 * std::cos(q1 + q2), 0, 0,        //
        0, 0, 1, 0;
    EXPECT_TRUE(matricesNear(Eigen::MatrixXd(J.topRows<3>()), Eigen::MatrixXd(Jp), 1e-15));
    // Angular rows (ERRATA 8): the tool turns about the vertical at q1' + q2' + q4'.
    Eigen::Matrix<double, 3, 4> Jo;
    Jo << 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 1;
    EXPECT_TRUE(matricesNear(Eigen::MatrixXd(J.bottomRows<3>()), Eigen::MatrixXd(Jo), 1e-15));
  }
}

}  // namespace
}  // namespace kinelab::test
