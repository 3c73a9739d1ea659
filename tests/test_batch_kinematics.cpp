// Batch FK and Jacobians: each configuration's result exactly the single call's, for any count of
// configurations and threads (the sanitizer and TSan builds run this, the Python module's batch
// calls being off there), and a value that is not finite named before any work.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "batch_kinematics.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "robot_library.hpp"

namespace kinelab::test {
namespace {

std::vector<double> configurations(const Robot& robot, std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> q;
  for (std::size_t k = 0; k < count; ++k)
    for (const Joint& joint : robot.joints())
      q.push_back(std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng));
  return q;
}

TEST(BatchKinematics, EachConfigurationIsTheSingleCallsToTheBit) {
  for (const char* name : {"seed-scara", "puma560", "panda"}) {
    const Robot robot = loadRobot(name);
    const auto n = static_cast<std::size_t>(robot.dof());
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{97}}) {
      const std::vector<double> q = configurations(robot, count, 5);
      for (const unsigned threads : {0u, 1u, 2u, 7u, 1000u}) {
        std::vector<double> poses(16 * count), jacobians(6 * n * count);
        forwardKinematicsBatch(robot, q.data(), count, poses.data(), threads);
        geometricJacobianBatch(robot, q.data(), count, jacobians.data(), threads);
        for (std::size_t k = 0; k < count; ++k) {
          const Eigen::VectorXd qk = Eigen::Map<const Eigen::VectorXd>(q.data() + k * n, robot.dof());
          const Eigen::Matrix4d T = forwardKinematics(robot, qk).matrix();
          const Matrix6Xd J = geometricJacobian(robot, qk);
          for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(poses[16 * k + 4 * r + c], T(r, c)) << name << " " << k;
          for (int r = 0; r < 6; ++r)
            for (int c = 0; c < robot.dof(); ++c)
              ASSERT_EQ(jacobians[6 * n * k + n * r + c], J(r, c)) << name << " " << k << " threads " << threads;
        }
      }
    }
  }
}

TEST(BatchKinematics, AValueThatIsNotFiniteIsNamedBeforeAnyWork) {
  const Robot robot = loadRobot("seed-scara");
  std::vector<double> q = configurations(robot, 3, 1);
  q[2 * 4 + 2] = std::nan("");
  std::vector<double> poses(16 * 3, -7.0);
  try {
    forwardKinematicsBatch(robot, q.data(), 3, poses.data());
    FAIL() << "a NaN was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "configuration 2, d3: joint value is not a finite number");
  }
  EXPECT_EQ(poses[0], -7.0) << "nothing written";
}

}  // namespace
}  // namespace kinelab::test
