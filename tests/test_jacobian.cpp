// Jacobians against central differences and textbook closed forms; the analysis of J.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "orientation.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

// Central differences with h = 1e-6: truncation error ~h^2 * |third derivative| ~ 1e-12 for
// metre-scale arms, rounding ~eps/h ~ 2e-10. 1e-8 sits above both and far below any wrong column.
constexpr double kStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-8;

Matrix6Xd centralDifferenceJacobian(const Robot& robot, const Eigen::VectorXd& q) {
  Matrix6Xd J(6, robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += kStep;
    minus[i] -= kStep;
    const Eigen::Isometry3d Tp = forwardKinematics(robot, plus), Tm = forwardKinematics(robot, minus);
    J.col(i).head<3>() = (Tp.translation() - Tm.translation()) / (2 * kStep);
    const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());  // rotation over 2h, base frame
    J.col(i).tail<3>() = dR.angle() * dR.axis() / (2 * kStep);
  }
  return J;
}

class JacobianPresets : public ::testing::TestWithParam<const char*> {};

TEST_P(JacobianPresets, GeometricJacobianMatchesCentralDifferences) {
  const Robot robot = loadRobot(GetParam());
  std::mt19937_64 rng(21);
  for (int sample = 0; sample < 200; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    ASSERT_TRUE(
        matricesNear(geometricJacobian(robot, q), centralDifferenceJacobian(robot, q), kFiniteDifferenceTolerance))
        << "q = " << q.transpose();
  }
}

TEST_P(JacobianPresets, ToolJacobianIsTheBaseJacobianRotatedIntoTheToolFrame) {
  const Robot robot = loadRobot(GetParam());
  std::mt19937_64 rng(22);
  const Eigen::VectorXd q = randomConfiguration(robot, rng);
  const Eigen::Matrix3d R = forwardKinematics(robot, q).linear();
  const Matrix6Xd J = geometricJacobian(robot, q), Jt = toolJacobian(robot, q);
  EXPECT_TRUE(matricesNear(Eigen::MatrixXd(R * Jt.topRows<3>()), Eigen::MatrixXd(J.topRows<3>()), 1e-13));
  EXPECT_TRUE(matricesNear(Eigen::MatrixXd(R * Jt.bottomRows<3>()), Eigen::MatrixXd(J.bottomRows<3>()), 1e-13));
}

TEST_P(JacobianPresets, AnalyticalJacobianMatchesDifferencesOfTheEulerAngles) {
  const Robot robot = loadRobot(GetParam());
  std::mt19937_64 rng(23);
  int checked = 0;
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    for (const EulerConvention convention : {EulerConvention::Zyz, EulerConvention::Rpy}) {
      const AnalyticalJacobian JA = analyticalJacobian(robot, q, convention);
      auto angles = [&](const Eigen::VectorXd& at) {
        const Eigen::Matrix3d R = forwardKinematics(robot, at).linear();
        const EulerAngles e = convention == EulerConvention::Zyz ? zyzFromRotation(R) : rpyFromRotation(R);
        return Eigen::Vector3d(e.first, e.second, e.third);
      };
      if (!JA.defined) continue;
      // Skip samples close to a representation singularity or an angle wrap, where differences of
      // the extracted angles are meaningless.
      const double distance = convention == EulerConvention::Zyz ? std::sin(JA.angles[1]) : std::cos(JA.angles[1]);
      if (std::abs(distance) < 0.05 || (JA.angles.cwiseAbs().array() > kPi - 0.05).any()) continue;
      for (int i = 0; i < robot.dof(); ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += kStep;
        minus[i] -= kStep;
        const Eigen::Vector3d rate = (angles(plus) - angles(minus)) / (2 * kStep);
        ASSERT_TRUE(matricesNear(Eigen::Vector3d(JA.J.col(i).tail<3>()), rate, 1e-6)) << "column " << i;
      }
      ++checked;
    }
  }
  if (robot.dof() >= 6) {
    EXPECT_GT(checked, 50);  // the test looked at enough samples to mean something
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, JacobianPresets, ::testing::ValuesIn(kPresets));

TEST(Jacobian, ScaraAnalyticalJacobianIsUndefinedForZyzAndSaysWhy) {
  // ERRATA 6 and 8: the SCARA tool points down, theta = pi, T(phi) is singular.
  const Robot robot = loadRobot("seed-scara");
  const Eigen::Vector4d q(0.3, -0.7, 0.5, 0.2);
  const AnalyticalJacobian zyz = analyticalJacobian(robot, q, EulerConvention::Zyz);
  EXPECT_FALSE(zyz.defined);
  EXPECT_NE(zyz.reason.find("phi - psi"), std::string::npos) << zyz.reason;
  EXPECT_EQ(zyz.J.size(), 0);
  // RPY is defined there (pitch = 0) and its yaw row is the rate q1' + q2' + q4'.
  const AnalyticalJacobian rpy = analyticalJacobian(robot, q, EulerConvention::Rpy);
  ASSERT_TRUE(rpy.defined);
  EXPECT_TRUE(matricesNear(Eigen::RowVector4d(rpy.J.row(5)), Eigen::RowVector4d(1, 1, 0, 1), 1e-12));
}

TEST(Jacobian, PlanarTwoLinkManipulabilityIsA1A2SinQ2) {
  // Siciliano eq. 3.56: w = a1 a2 |sin q2| for the planar 2R position Jacobian.
  const Robot robot = loadRobot("planar-2r");
  for (double q2 : {-2.5, -1.0, 0.3, 1.2, 3.0}) {
    const Eigen::Vector2d q(0.4, q2);
    const Matrix6Xd J = geometricJacobian(robot, q);
    const Eigen::MatrixXd Jxy = J.topRows<2>();
    EXPECT_NEAR(analyzeJacobian(Jxy).manipulability, std::abs(std::sin(q2)), 1e-12);
  }
  const Eigen::MatrixXd stretched = geometricJacobian(robot, Eigen::Vector2d(0.4, 0.0)).topRows<2>();
  const JacobianAnalysis a = analyzeJacobian(stretched);
  EXPECT_EQ(a.rank, 1);
  EXPECT_TRUE(std::isinf(a.condition_number));
  EXPECT_NEAR(a.manipulability, 0.0, 1e-15);
}

TEST(Jacobian, SeedStartIsSingularAndFullRankElsewhere) {
  // ERRATA 10: q = (0, 0, 0.5, 0) stretches the arm; the first two columns become parallel.
  const Robot robot = loadRobot("seed-scara");
  const JacobianAnalysis singular = analyzeJacobian(geometricJacobian(robot, Eigen::Vector4d(0, 0, 0.5, 0)));
  EXPECT_EQ(singular.rank, 3);
  const JacobianAnalysis regular = analyzeJacobian(geometricJacobian(robot, Eigen::Vector4d(0.2, -1.0, 0.5, 0)));
  EXPECT_EQ(regular.rank, 4);
  EXPECT_TRUE(std::isfinite(regular.condition_number));
}

TEST(Jacobian, VelocityEllipsoidAxesAreOrthonormalAndScaleTheImageOfTheUnitSphere) {
  const Robot robot = loadRobot("puma560");
  std::mt19937_64 rng(24);
  const Eigen::VectorXd q = randomConfiguration(robot, rng);
  const Eigen::MatrixXd Jv = geometricJacobian(robot, q).topRows<3>();
  const VelocityEllipsoid e = velocityEllipsoid(Jv);
  EXPECT_TRUE(matricesNear(Eigen::Matrix3d(e.axes.transpose() * e.axes), Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(e.axes.determinant(), 1.0, 1e-12);
  // J_v J_v^T = A diag(r^2) A^T.
  const Eigen::Matrix3d reconstructed = e.axes * e.radii.cwiseAbs2().asDiagonal() * e.axes.transpose();
  EXPECT_TRUE(matricesNear(reconstructed, Eigen::Matrix3d(Jv * Jv.transpose()), 1e-12));
  EXPECT_GE(e.radii[0], e.radii[1]);
  EXPECT_GE(e.radii[1], e.radii[2]);
}

TEST(Jacobian, PrismaticColumnIsItsAxis) {
  const Robot robot = loadRobot("stanford");
  std::mt19937_64 rng(25);
  const Eigen::VectorXd q = randomConfiguration(robot, rng);
  const Matrix6Xd J = geometricJacobian(robot, q);
  EXPECT_NEAR(J.col(2).head<3>().norm(), 1.0, 1e-14);
  EXPECT_EQ(J.col(2).tail<3>().norm(), 0.0);
}

TEST(Jacobian, RejectsBadConfigurations) {
  const Robot robot = loadRobot("seed-scara");
  EXPECT_THROW(geometricJacobian(robot, Eigen::Vector3d(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(geometricJacobian(robot, Eigen::Vector4d(0, std::nan(""), 0.5, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
