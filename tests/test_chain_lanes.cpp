// The batch walks: walkChainLanes lane by lane equal to walkChain to the bit, on every preset and
// on URDF chains (whose leads are general rotations); foldChainHolding equal to the full chain with
// the held joints at their values.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "chain_lanes.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

std::vector<std::string> chainsToWalk() {
  std::vector<std::string> names = presetNames();
  for (const char* urdf : {"/panda.urdf", "/seed-scara.urdf", "/ur5-like.urdf"})
    names.push_back(std::string(KINELAB_TEST_DATA) + urdf);
  return names;
}

template <bool kToolRotation>
void expectLanesEqualTheScalarWalk(const Robot& robot, std::mt19937_64& rng) {
  LaneJoints lanes;
  std::vector<Eigen::VectorXd> qs;
  for (int l = 0; l < kLanes; ++l) {
    qs.push_back(randomConfiguration(robot, rng));
    for (int i = 0; i < robot.dof(); ++i) lanes.q[i][l] = qs.back()[i];
  }
  LaneFrame frame;
  walkChainLanes<kToolRotation>(robot.folded(), lanes, frame);
  for (int l = 0; l < kLanes; ++l) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    walkChain<kToolRotation>(robot.folded(), qs[l].data(), R, p,
                             [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
    for (int r = 0; r < 3; ++r) {
      ASSERT_EQ(frame.p[r][l], p[r]) << robot.name() << " lane " << l << " p(" << r << ")";
      if (!kToolRotation) continue;
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(frame.R[3 * c + r][l], R(r, c)) << robot.name() << " lane " << l << " R(" << r << ", " << c << ")";
    }
  }
}

TEST(ChainLanes, EachLaneIsTheScalarWalkToTheBit) {
  std::mt19937_64 rng(8);
  for (const std::string& name : chainsToWalk()) {
    const Robot robot = loadRobot(name);
    for (int group = 0; group < 16; ++group) {
      expectLanesEqualTheScalarWalk<true>(robot, rng);
      expectLanesEqualTheScalarWalk<false>(robot, rng);
    }
  }
}

TEST(ChainLanes, AHeldChainIsTheFullChainWithThoseJointsAtTheirValues) {
  std::mt19937_64 rng(9);
  for (const std::string& name : chainsToWalk()) {
    const Robot robot = loadRobot(name);
    for (int sample = 0; sample < 32; ++sample) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      std::vector<std::optional<double>> held(static_cast<std::size_t>(robot.dof()));
      std::vector<double> free_values;
      for (int i = 0; i < robot.dof(); ++i) {
        if ((sample >> (i % 5)) & 1)
          held[i] = q[i];
        else
          free_values.push_back(q[i]);
      }
      const FoldedChain chain = foldChainHolding(robot.links(), robot.base(), robot.tool(), held);
      ASSERT_EQ(chain.joints.size(), free_values.size());
      Eigen::Matrix3d R, R_full;
      Eigen::Vector3d p, p_full;
      walkChain(chain, free_values.data(), R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
      walkChain(robot.folded(), q.data(), R_full, p_full, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
      // The same products in another grouping: rounding of a few ulp of metre-scale values.
      ASSERT_TRUE(matricesNear(R, R_full, 1e-12)) << name << " sample " << sample;
      ASSERT_TRUE(matricesNear(p, p_full, 1e-12)) << name << " sample " << sample;
    }
  }
}

TEST(ChainLanes, HeldValuesMustBeOnePerJoint) {
  const Robot robot = loadRobot("seed-scara");
  EXPECT_EQ(invalidArgumentMessage([&] {
              foldChainHolding(robot.links(), robot.base(), robot.tool(), std::vector<std::optional<double>>(3));
            }),
            "foldChainHolding: 3 held values for 4 joints");
}

}  // namespace
}  // namespace kinelab::test
