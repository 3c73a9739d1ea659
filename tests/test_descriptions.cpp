// The three descriptions of a robot (D-H table, elementary transforms, screw axes) and the compiled
// chain agree, and files written in each form describe the same seed SCARA.
#include <gtest/gtest.h>

#include "forward_kinematics.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "text_file.hpp"

namespace kinelab::test {
namespace {

// Four independent products of the same transforms in double precision: agreement to rounding
// (~1e-15 for unit-scale chains); 1e-12 is the bound and leaves room for 7-joint chains.
constexpr double kTolerance = 1e-12;

class Descriptions : public ::testing::TestWithParam<const char*> {};

TEST_P(Descriptions, DhEtsScrewsAndCompiledChainGiveTheSamePose) {
  const Robot robot = loadRobot(GetParam());
  std::mt19937_64 rng(11);
  for (int sample = 0; sample < 1000; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    const Eigen::Matrix4d fast = forwardKinematics(robot, q).matrix();
    ASSERT_TRUE(matricesNear(fast, forwardKinematicsDh(robot, q).matrix(), kTolerance)) << "D-H, q = " << q.transpose();
    ASSERT_TRUE(matricesNear(fast, forwardKinematicsEts(robot, q).matrix(), kTolerance))
        << "ETS, q = " << q.transpose();
    ASSERT_TRUE(matricesNear(fast, forwardKinematicsScrews(robot, q).matrix(), kTolerance))
        << "PoE, q = " << q.transpose();
    ASSERT_TRUE(matricesNear(fast, linkFrames(robot, q).tool.matrix(), kTolerance)) << "frames, q = " << q.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, Descriptions, ::testing::ValuesIn(kPresets));

// A robot file's tool rotation need only be orthonormal to 1e-6. One that is nearly Rx(60 deg)
// (its cos and sin written to 7 and 6 digits) must be applied as written, not as Rx of its first
// column, or the compiled chain would part from the other descriptions by ~4e-7.
TEST(Descriptions, ANearlyAxisToolRotationIsAppliedAsWritten) {
  const std::string seed = readTextFile(assetDirectory() + "/robots/seed-scara.yaml");
  const std::string rpy = "tool:\n  rpy: [180, 0, 0]";
  ASSERT_NE(seed.find(rpy), std::string::npos);
  std::string text = seed;
  text.replace(text.find(rpy), rpy.size(), "tool:\n  rotation: [[1, 0, 0], [0, 0.5, -0.8660254], [0, 0.866025, 0.5]]");
  const Robot robot = parseRobotFile(text, assetDirectory() + "/robots/nearly-rx60.yaml");  // its meshes found
  std::mt19937_64 rng(3);
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    ASSERT_TRUE(matricesNear(forwardKinematics(robot, q).matrix(), linkFrames(robot, q).tool.matrix(), kTolerance))
        << "q = " << q.transpose();
  }
}

TEST(Descriptions, SeedScaraWrittenAsEtsAndAsScrewsIsTheDhPreset) {
  const Robot dh = loadRobot("seed-scara");
  const Robot ets = loadRobotFile(dataFile("seed-scara-ets.yaml"));
  const Robot screws = loadRobotFile(dataFile("seed-scara-screws.yaml"));
  EXPECT_EQ(ets.primary(), DescriptionKind::ElementaryTransforms);
  EXPECT_EQ(screws.primary(), DescriptionKind::Screws);
  std::mt19937_64 rng(5);
  for (int sample = 0; sample < 1000; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(dh, rng);
    const Eigen::Matrix4d reference = forwardKinematicsDh(dh, q).matrix();
    for (const Robot* other : {&ets, &screws}) {
      ASSERT_TRUE(matricesNear(forwardKinematics(*other, q).matrix(), reference, kTolerance)) << other->name();
      ASSERT_TRUE(matricesNear(forwardKinematicsEts(*other, q).matrix(), reference, kTolerance)) << other->name();
      ASSERT_TRUE(matricesNear(forwardKinematicsScrews(*other, q).matrix(), reference, kTolerance)) << other->name();
    }
  }
}

TEST(Descriptions, DerivedScrewAxesOfTheSeedScaraAreTheTextbookOnes) {
  // Space-frame screws of the +x SCARA: joint axes vertical through (0,0), (a1,0), (a1+a2,0).
  const Robot robot = loadRobot("seed-scara");
  Vector6d S1, S2, S3, S4;
  S1 << 0, 0, 1, 0, 0, 0;
  S2 << 0, 0, 1, 0, -0.5, 0;  // v = -omega x p, p = (0.5, 0, 0)
  S3 << 0, 0, 0, 0, 0, 1;
  S4 << 0, 0, 1, 0, -1.0, 0;
  const auto& axes = robot.screws().axes;
  EXPECT_TRUE(matricesNear(axes[0], S1, 1e-15));
  EXPECT_TRUE(matricesNear(axes[1], S2, 1e-15));
  EXPECT_TRUE(matricesNear(axes[2], S3, 1e-15));
  EXPECT_TRUE(matricesNear(axes[3], S4, 1e-15));
}

TEST(Descriptions, ModifiedDhFramesSitOnTheirOwnJointAxes) {
  // Craig's frame i lies on joint i's axis: the joint frame and link frame share origin and z.
  const Robot robot = loadRobot("panda");
  std::mt19937_64 rng(2);
  const Eigen::VectorXd q = randomConfiguration(robot, rng);
  const FrameSet frames = linkFrames(robot, q);
  for (int i = 0; i < robot.dof(); ++i) {
    const Eigen::Vector3d z_link = frames.link[i + 1].linear().col(2);
    const Eigen::Vector3d z_joint = frames.joint[i].linear().col(2);
    EXPECT_TRUE(matricesNear(z_link, z_joint, 1e-12)) << "joint " << i + 1;
    const Eigen::Vector3d offset = frames.link[i + 1].translation() - frames.joint[i].translation();
    EXPECT_LT(offset.cross(z_joint).norm(), 1e-12) << "frame " << i + 1 << " is off joint " << i + 1 << "'s axis";
  }
}

}  // namespace
}  // namespace kinelab::test
