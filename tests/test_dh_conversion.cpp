// Converting a D-H table to the other convention keeps the arm: the tool pose at every q, and
// every mesh where it was; the table moves a and alpha one row along (checked by hand on the seed).
#include <gtest/gtest.h>

#include <random>

#include "dh_conversion.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

// FK of the two tables multiplies different factors; 1e-12 m is a few hundred roundings of
// products of order 1.
constexpr double kSameArm = 1e-12;

/// Same tool pose and same mesh placements at 200 seeded random configurations.
void expectSameArm(const Robot& a, const Robot& b, const std::string& what) {
  std::mt19937_64 rng(17);
  ASSERT_EQ(a.visuals().size(), b.visuals().size());
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = randomConfiguration(a, rng);
    EXPECT_TRUE(matricesNear(forwardKinematics(a, q).matrix(), forwardKinematics(b, q).matrix(), kSameArm)) << what;
    const FrameSet frames_a = linkFrames(a, q), frames_b = linkFrames(b, q);
    for (std::size_t v = 0; v < a.visuals().size(); ++v) {
      const int link = a.visuals()[v].link;
      EXPECT_TRUE(matricesNear((frames_a.link[link] * a.visuals()[v].origin).matrix(),
                               (frames_b.link[link] * b.visuals()[v].origin).matrix(), kSameArm))
          << what << ": mesh of link " << link;
    }
  }
}

TEST(DhConversion, EveryDhPresetKeepsItsToolAndMeshesInBothDirections) {
  for (const std::string& name : presetNames()) {
    const Robot robot = loadRobot(name);
    if (!robot.dh()) continue;
    const Robot other = withOtherDhConvention(robot);
    EXPECT_NE(other.dh()->convention, robot.dh()->convention) << name;
    expectSameArm(robot, other, name + " converted");
    const Robot back = withOtherDhConvention(other);
    EXPECT_EQ(back.dh()->convention, robot.dh()->convention) << name;
    expectSameArm(robot, back, name + " converted twice");
  }
}

TEST(DhConversion, TheSeedScarasTableMovesItsLinkLengthsOneRowDown) {
  // Standard a = (0.5, 0.5, 0, 0): modified rows carry a_{i-1} = (0, 0.5, 0.5, 0).
  const Robot modified = withOtherDhConvention(loadRobot("seed-scara"));
  ASSERT_EQ(modified.dh()->convention, DhConvention::Modified);
  const double expected[] = {0.0, 0.5, 0.5, 0.0};
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(modified.dh()->rows[i].a, expected[i]) << "row " << i + 1;
  // Modified frame 2 sits on joint 2's axis, 0.5 m out along x at q = 0; the standard frame 2
  // sits 0.5 m further, on joint 3's axis.
  const Eigen::VectorXd q = Eigen::Vector4d(0.0, 0.0, 0.5, 0.0);
  EXPECT_NEAR(linkFrames(modified, q).link[2].translation().x(), 0.5, 1e-15);
  EXPECT_NEAR(linkFrames(loadRobot("seed-scara"), q).link[2].translation().x(), 1.0, 1e-15);
  EXPECT_THROW(withOtherDhConvention(loadRobot(std::string(KINELAB_TEST_DATA) + "/offset-arm-ets.yaml")),
               std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
