// Workspace sampling: the seed SCARA's reach (ERRATA 13), orientation-only joints, determinism.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "workspace.hpp"

namespace kinelab::test {
namespace {

TEST(Workspace, SeedScaraReachIsASectorOfTheAnnulus) {
  // r^2 = a1^2 + a2^2 + 2 a1 a2 cos q2 with q2 in [-90, 45] deg: r in [sqrt(0.5), 1] m (ERRATA 13).
  const Robot robot = loadRobot("seed-scara");
  WorkspaceOptions options;
  options.grid = {91, 136, 4};  // per position joint: q4 only turns the tool
  const WorkspaceCloud cloud = sampleWorkspace(robot, options);
  EXPECT_EQ(cloud.points.size(), 91u * 136u * 4u);
  ASSERT_TRUE(cloud.radial_range.has_value());
  EXPECT_NEAR(cloud.radial_range->first, std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(cloud.radial_range->second, 1.0, 1e-6);
  EXPECT_EQ(cloud.orientation_only_joints, std::vector<int>{3});
  EXPECT_NEAR(cloud.box_min.z(), 0.25, 1e-6);
  EXPECT_NEAR(cloud.box_max.z(), 1.0, 1e-6);
  // q1 in [-90, 90] deg cuts the annulus to a sector: the elbow stays at x >= 0, the tool at x >= -a2.
  EXPECT_GT(cloud.box_min.x(), -0.5 - 1e-6);
}

TEST(Workspace, RandomSamplesAreReachableAndReproducible) {
  const Robot robot = loadRobot("puma560");
  WorkspaceOptions options;
  options.samples = 150000;  // more than two chunks, so both threads work
  options.nearest_limit = true;
  const WorkspaceCloud a = sampleWorkspace(robot, options), b = sampleWorkspace(robot, options);
  ASSERT_EQ(a.points.size(), 150000u);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.orientation_only_joints, (std::vector<int>{3, 4, 5}));  // the Puma's wrist centre is its tool point
  for (const auto& p : a.points) ASSERT_LT(p.norm(), 0.4318 + 0.4318 + 0.0203 + 0.15005);
  for (const auto j : a.nearest_limit) ASSERT_LT(j, 3);
}

/// The random cloud's draws replayed outside the sampler: SplitMix64 (Steele, Lea and Flood 2014)
/// seeded per chunk of 2^16 samples as workspace.cpp seeds it, each sample's moving joints drawn in
/// order, the others at their range centres.
std::vector<Eigen::VectorXd> replayedRandomConfigurations(const Robot& robot, const WorkspaceCloud& cloud,
                                                          std::uint64_t seed, long samples) {
  std::vector<Eigen::VectorXd> qs;
  for (long chunk = 0; chunk * 65536 < samples; ++chunk) {
    std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(chunk) * 0xD1B54A32D192ED03ull;
    auto uniform01 = [&state] {
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    for (long index = chunk * 65536; index < std::min(samples, (chunk + 1) * 65536); ++index) {
      Eigen::VectorXd q(robot.dof());
      for (int i = 0; i < robot.dof(); ++i) q[i] = 0.5 * (robot.joints()[i].lower + robot.joints()[i].upper);
      for (const int i : cloud.position_joints)
        q[i] = robot.joints()[i].lower + (robot.joints()[i].upper - robot.joints()[i].lower) * uniform01();
      qs.push_back(q);
    }
  }
  return qs;
}

TEST(Workspace, RandomPointsAreForwardKinematicsOfTheirDraws) {
  // The plain random path walks eight samples at a time on a chain with the orientation-only joints
  // folded in: each point against forwardKinematics of its configuration, on one thread and two, for
  // sample counts that leave a part-filled last group and a second chunk.
  for (const char* name : {"seed-scara", "stanford", "panda"}) {
    const Robot robot = loadRobot(name);
    for (const long samples : {5L, 1003L, 65539L}) {
      for (const unsigned threads : {1u, 2u}) {
        WorkspaceOptions options;
        options.samples = samples;
        options.seed = 7;
        options.threads = threads;
        const WorkspaceCloud cloud = sampleWorkspace(robot, options);
        const std::vector<Eigen::VectorXd> qs = replayedRandomConfigurations(robot, cloud, 7, samples);
        ASSERT_EQ(cloud.points.size(), qs.size());
        for (std::size_t k = 0; k < qs.size(); k += (k < 2000 ? 1 : 97)) {
          const Eigen::Vector3f expected = forwardKinematics(robot, qs[k]).translation().cast<float>();
          // float points of metre-scale arms: a few float ulp from another grouping of the products
          ASSERT_TRUE(matricesNear(cloud.points[k], expected, 1e-6)) << name << " sample " << k;
        }
      }
    }
  }
}

TEST(Workspace, ManipulabilityMatchesTheJacobian) {
  const Robot robot = loadRobot("planar-2r");
  WorkspaceOptions options;
  options.grid = {3, 5};
  options.manipulability = true;
  const WorkspaceCloud cloud = sampleWorkspace(robot, options);
  ASSERT_EQ(cloud.manipulability.size(), 15u);
  // Planar 2R: J_v has singular values whose product is a1 a2 |sin q2| (Siciliano eq. 3.56).
  for (int k = 0; k < 15; ++k) {
    const double q2 = -kPi + 2 * kPi * (k % 5) / 4.0;  // the last joint varies fastest
    EXPECT_NEAR(cloud.manipulability[k], std::abs(std::sin(q2)), 1e-6) << k;
  }
}

TEST(Workspace, GridOfTheFastPathEqualsForwardKinematicsPointByPoint) {
  // The nested-loop grid shares frames between configurations; check it against plain FK.
  const Robot robot = loadRobot("stanford");
  WorkspaceOptions options;
  options.grid = {4, 3, 5, 2, 3, 1};  // q6 turns about the tool point: it only turns the tool
  const WorkspaceCloud cloud = sampleWorkspace(robot, options);
  ASSERT_EQ(cloud.points.size(), 4u * 3 * 5 * 2 * 3);
  EXPECT_EQ(cloud.orientation_only_joints, std::vector<int>{5});
  std::size_t index = 0;
  Eigen::VectorXd q(6);
  const std::vector<int>& g = options.grid;
  auto value = [&](int joint, int step) {
    const Joint& j = robot.joints()[joint];
    return g[joint] == 1 ? 0.5 * (j.lower + j.upper) : j.lower + (j.upper - j.lower) * step / (g[joint] - 1);
  };
  for (int a = 0; a < g[0]; ++a)
    for (int b = 0; b < g[1]; ++b)
      for (int c = 0; c < g[2]; ++c)
        for (int d = 0; d < g[3]; ++d)
          for (int e = 0; e < g[4]; ++e)
            for (int f = 0; f < g[5]; ++f) {
              q << value(0, a), value(1, b), value(2, c), value(3, d), value(4, e), value(5, f);
              const Eigen::Vector3f expected = forwardKinematics(robot, q).translation().cast<float>();
              ASSERT_TRUE(matricesNear(cloud.points[index++], expected, 1e-6)) << index - 1;
            }
}

/// The grid's points against forwardKinematics; `counts` has one count per joint (1: its range centre).
void expectGridIsForwardKinematics(const Robot& robot, const std::vector<int>& counts) {
  WorkspaceOptions options;
  options.grid = counts;
  const WorkspaceCloud cloud = sampleWorkspace(robot, options);
  std::size_t total = 1;
  for (const int count : counts) total *= static_cast<std::size_t>(count);
  ASSERT_EQ(cloud.points.size(), total);
  Eigen::VectorXd q(robot.dof());
  for (std::size_t index = 0; index < total; ++index) {
    std::size_t rest = index;  // the last joint varies fastest
    for (int i = robot.dof() - 1; i >= 0; --i) {
      const Joint& j = robot.joints()[i];
      const auto step = static_cast<int>(rest % static_cast<std::size_t>(counts[i]));
      rest /= static_cast<std::size_t>(counts[i]);
      q[i] = counts[i] == 1 ? 0.5 * (j.lower + j.upper) : j.lower + (j.upper - j.lower) * step / (counts[i] - 1);
    }
    const Eigen::Vector3f expected = forwardKinematics(robot, q).translation().cast<float>();
    ASSERT_TRUE(matricesNear(cloud.points[index], expected, 1e-6)) << robot.name() << " point " << index;
  }
}

TEST(Workspace, GridsOfOneOrNoJointThatMovesTheToolPoint) {
  // Joint 2 turns about the tool point (a = d = 0 after it): joint 1 alone moves it, revolute or
  // prismatic, so the grid is its row of values alone.
  const Joint turn{"q2", JointType::Revolute, -1.0, 2.0};
  auto named = [](const char* name) {
    Robot::Info info;
    info.name = name;
    return info;
  };
  const Robot revolute = Robot::fromDh(named("r-r"), {Joint{"q1", JointType::Revolute, -1.5, 0.5}, turn},
                                       DhTable{DhConvention::Standard, {DhRow{0.5, 0.3, 0.2, 0.1}, DhRow{}}});
  expectGridIsForwardKinematics(revolute, {7, 1});
  const Robot prismatic = Robot::fromDh(named("p-r"), {Joint{"d1", JointType::Prismatic, 0.1, 0.4}, turn},
                                        DhTable{DhConvention::Standard, {DhRow{0.3, 0.5, 0.0, 0.2}, DhRow{}}});
  expectGridIsForwardKinematics(prismatic, {5, 1});
  // A single joint about the tool point: nothing moves it, and the grid is one point.
  const Robot still = Robot::fromDh(named("r"), {turn}, DhTable{DhConvention::Standard, {DhRow{0, 0.4, 0, 0}}});
  WorkspaceOptions options;
  options.grid = {9};
  const WorkspaceCloud cloud = sampleWorkspace(still, options);
  ASSERT_EQ(cloud.points.size(), 1u);
  EXPECT_EQ(cloud.orientation_only_joints, std::vector<int>{0});
  EXPECT_TRUE(matricesNear(cloud.points[0], Eigen::Vector3f::Zero(), 0.0));
}

TEST(Workspace, BadOptionsAreRejected) {
  const Robot robot = loadRobot("seed-scara");
  WorkspaceOptions options;
  options.grid = {10, 10};
  EXPECT_THROW(sampleWorkspace(robot, options), std::invalid_argument);
  options.grid = {10, 0, 10};
  EXPECT_THROW(sampleWorkspace(robot, options), std::invalid_argument);
  options.grid.clear();
  options.samples = 0;
  EXPECT_THROW(sampleWorkspace(robot, options), std::invalid_argument);
}

TEST(Workspace, GridCountsWhoseProductWouldWrapAreRefused) {
  // 2^16 per joint on four joints is 2^64 points: the product used to wrap to 0 (and other counts
  // to a small number that passed the limit, then the sampler wrote past its buffer).
  const Robot robot = loadRobot("planar-2r");
  WorkspaceOptions options;
  options.grid = {1 << 16, 1 << 16};
  EXPECT_EQ(invalidArgumentMessage([&] { sampleWorkspace(robot, options); }),
            "a grid of more than 50,000,000 points (the product of the counts per joint)");
  const Robot panda = loadRobot("panda");
  options.grid = {65536, 65536, 65536, 65536, 65536, 65536, 65536};
  EXPECT_EQ(invalidArgumentMessage([&] { sampleWorkspace(panda, options); }),
            "a grid of more than 50,000,000 points (the product of the counts per joint)");
}

TEST(Workspace, WorkIsBoundedByJointsAndTheManipulability) {
  const Robot panda = loadRobot("panda");
  EXPECT_EQ(workspaceWorkProblem(panda, 50'000'000, false), "");
  EXPECT_EQ(workspaceWorkProblem(panda, 6'250'000, true), "");
  EXPECT_EQ(workspaceWorkProblem(panda, 50'000'000, true),
            "panda: 50,000,000 samples x 7 joints x 8 (manipulability) is 2,800,000,000 joint evaluations; at most "
            "350,000,000 (6,250,000 samples for this robot)");
  WorkspaceOptions options;
  options.samples = 50'000'000;
  options.manipulability = true;
  EXPECT_CONTAINS(invalidArgumentMessage([&] { sampleWorkspace(panda, options); }),
                  "joint evaluations; at most 350,000,000");
}

}  // namespace
}  // namespace kinelab::test
