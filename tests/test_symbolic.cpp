// Symbolic forward kinematics against numbers: every preset's multiplied-out pose equals its FK
// at 1000 configurations with parameters as numbers (50 with every parameter a kept symbol); the seed SCARA's pose
// has ERRATA 1's form term for term; constant angles fold exactly; numbers print as written.
#include <gtest/gtest.h>

#include <random>

#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "derivation.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

using symbolic::SymbolicForwardKinematics;

constexpr DescriptionKind kDh = DescriptionKind::DenavitHartenberg;

SymbolicForwardKinematics deriveForwardKinematics(const Robot& robot, const std::vector<bool>& kept = {}) {
  return symbolic::deriveForwardKinematics(robot, kDh, kept);
}

std::string entry(const SymbolicForwardKinematics& fk, int row, int column) {
  return symbolic::text(fk.tool.withAngleSums().m[row][column], fk.names);
}

TEST(SymbolicKinematics, TheSeedScarasPoseIsTheErratasFormTermForTerm) {
  const SymbolicForwardKinematics fk = deriveForwardKinematics(loadRobot("seed-scara"));
  // ERRATA 1: [[c, s, 0], [s, -c, 0], [0, 0, -1]] with c = cos(q1+q2+q4), and eq. 1.7's position
  // column with the arm along +x at q = 0: a1 cos q1 + a2 cos(q1+q2), a1 sin q1 + a2 sin(q1+q2), d3.
  EXPECT_EQ(entry(fk, 0, 0), "cos(q1+q2+q4)");
  EXPECT_EQ(entry(fk, 0, 1), "sin(q1+q2+q4)");
  EXPECT_EQ(entry(fk, 0, 2), "0");
  EXPECT_EQ(entry(fk, 1, 0), "sin(q1+q2+q4)");
  EXPECT_EQ(entry(fk, 1, 1), "-cos(q1+q2+q4)");
  EXPECT_EQ(entry(fk, 2, 2), "-1");
  EXPECT_EQ(entry(fk, 0, 3), "0.5*(cos(q1) + cos(q1+q2))");  // SymPy's trigsimp form
  EXPECT_EQ(entry(fk, 1, 3), "0.5*(sin(q1) + sin(q1+q2))");
  EXPECT_EQ(entry(fk, 2, 3), "d3");
  // With a1 and a2 kept as symbols, and c12 abbreviations.
  SymbolicForwardKinematics kept =
      deriveForwardKinematics(loadRobot("seed-scara"), {true, false, false, false, true});  // a1 and a2
  EXPECT_EQ(entry(kept, 0, 3), "a1*cos(q1) + a2*cos(q1+q2)");
  kept.names.abbreviate = true;
  EXPECT_EQ(entry(kept, 1, 3), "a1*s1 + a2*s12");
  EXPECT_EQ(entry(kept, 0, 0), "c124");
}

TEST(SymbolicKinematics, NumbersPrintAsTheRobotFileGivesThemAndRightAnglesFoldExactly) {
  const SymbolicForwardKinematics puma = deriveForwardKinematics(loadRobot("puma560"));
  const std::string pz = entry(puma, 2, 3);
  EXPECT_NE(pz.find("0.4318"), std::string::npos) << pz;
  EXPECT_EQ(pz.find("2159"), std::string::npos) << pz;
  // The Panda's alphas are 1.570796326794897 (90 deg to 1e-15): no 6e-17 survives anywhere.
  for (const char* name : {"puma560", "panda", "stanford"}) {
    const SymbolicForwardKinematics fk = deriveForwardKinematics(loadRobot(name));
    for (const auto& row : fk.tool.m)
      for (const symbolic::Polynomial& p : row)
        for (const auto& [monomial, c] : p.terms()) ASSERT_GT(std::abs(c), 1e-9) << name << ": " << c;
  }
  // The Puma's tool position folds to SymPy's trigsimp form (3 and 4 terms after angle sums).
  EXPECT_EQ(puma.tool.withAngleSums().m[2][3].terms().size(), 3u) << pz;
}

TEST(SymbolicKinematics, EveryPresetsProductIsItsForwardKinematicsAtAThousandConfigurations) {
  std::mt19937_64 random(11);
  for (const char* name : {"seed-scara", "planar-2r", "puma560", "stanford", "panda"}) {
    const Robot robot = loadRobot(name);
    const SymbolicForwardKinematics numbers = deriveForwardKinematics(robot);
    const SymbolicForwardKinematics symbols =
        deriveForwardKinematics(robot, std::vector<bool>(4 * static_cast<std::size_t>(robot.dof()), true));
    const symbolic::Transform simplified = numbers.tool.withAngleSums();
    for (int k = 0; k < 1000; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, random);
      const std::vector<double> values(q.data(), q.data() + q.size());
      const Eigen::Matrix4d expected = forwardKinematics(robot, q).matrix();
      ASSERT_TRUE(matricesNear(numbers.tool.evaluate(values, {}), expected, 1e-12)) << name << " at " << q.transpose();
      ASSERT_TRUE(matricesNear(simplified.evaluate(values, {}), expected, 1e-12)) << name;
      if (k % 20 == 0) {  // every parameter a symbol: thousands of terms for the Panda, so 50 configurations
        ASSERT_TRUE(matricesNear(symbols.tool.evaluate(values, symbols.parameter_values), expected, 1e-12)) << name;
      }
      const int i = k % robot.dof();
      ASSERT_TRUE(matricesNear(numbers.cumulative[static_cast<std::size_t>(i)].evaluate(values, {}),
                               linkFrames(robot, q).link[static_cast<std::size_t>(i) + 1].matrix(), 1e-12))
          << name << ": T_0^" << i + 1;
    }
  }
}

TEST(SymbolicKinematics, ARobotWithoutADhTableIsRefusedByName) {
  Robot::Info info;
  info.name = "one-slide";
  const Robot ets = Robot::fromEts(info, {Joint{"d1", JointType::Prismatic, 0.0, 1.0}},
                                   {ElementaryTransform{false, Axis::X, 0.0, 0}});
  try {
    deriveForwardKinematics(ets);
    ADD_FAILURE() << "an ETS robot was derived as if it had a D-H table";
  } catch (const std::invalid_argument& e) {
    EXPECT_CONTAINS(e.what(), "one-slide has no D-H table");
  }
}

TEST(SymbolicKinematics, AChainTooLongToReadFailsInMomentsNamingTheJoint) {
  // 40 joints, each axis tilted 0.3 rad from the last: the terms double with each joint.
  Robot::Info info;
  info.name = "long-chain";
  std::vector<Joint> joints;
  ElementaryTransformSequence ets;
  for (int j = 0; j < 40; ++j) {
    joints.push_back(Joint{"q" + std::to_string(j + 1), JointType::Revolute, -3.0, 3.0});
    ets.push_back({true, Axis::Z, 0.0, j});
    ets.push_back({true, Axis::X, 0.3, -1});
    ets.push_back({false, Axis::X, 0.1, -1});
  }
  const Robot robot = Robot::fromEts(info, joints, ets);
  try {
    symbolic::deriveForwardKinematics(robot, DescriptionKind::ElementaryTransforms);
    ADD_FAILURE() << "a 40-joint general chain was multiplied out";
  } catch (const std::length_error& e) {
    EXPECT_CONTAINS(e.what(), "long-chain: the product has ");
    EXPECT_CONTAINS(e.what(), "keep fewer parameters as symbols, or derive a shorter chain");
  }
}

TEST(SymbolicKinematics, EveryPresetsElementaryTransformsAndScrewsGiveItsForwardKinematics) {
  std::mt19937_64 random(16);
  for (const char* name : {"seed-scara", "planar-2r", "puma560", "stanford", "panda"}) {
    const Robot robot = loadRobot(name);
    const SymbolicForwardKinematics ets =
        symbolic::deriveForwardKinematics(robot, DescriptionKind::ElementaryTransforms);
    const SymbolicForwardKinematics screws = symbolic::deriveForwardKinematics(robot, DescriptionKind::Screws);
    ASSERT_EQ(ets.joint.size(), static_cast<std::size_t>(robot.dof())) << name;
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, random);
      const std::vector<double> values(q.data(), q.data() + q.size());
      const Eigen::Matrix4d expected = forwardKinematics(robot, q).matrix();
      ASSERT_TRUE(matricesNear(ets.tool.withAngleSums().evaluate(values, {}), expected, 1e-12)) << name;
      ASSERT_TRUE(matricesNear(screws.tool.withAngleSums().evaluate(values, {}), expected, 1e-12)) << name;
    }
  }
}

TEST(SymbolicKinematics, TheReportsHtmChainHasEq17sPositionColumnAndTheErratasRotation) {
  // Eq. 1.3-1.6 with the arm along +y at q = 0 and ERRATA 1's tool Rz(q4) Rx(pi) in place of eq.
  // 1.6's reflection (which a robot file refuses: RobotFile.SeedEquation16IsRejectedAsAReflection). Keeping the
  // link lengths (e2, e4) and the base height (e5) as symbols gives eq. 1.7 term for term.
  const symbolic::Derivation d = symbolic::derive(loadRobot(dataFile("report-htm-scara.yaml")),
                                                  symbolic::DerivationRequest{}.keeping({"e2", "e4", "e5"}));
  const symbolic::Transform T = d.fk.tool.withAngleSums();
  auto entry = [&](int r, int c) { return symbolic::text(T.m[r][c], d.fk.names); };
  EXPECT_EQ(entry(0, 3), "-e2*sin(q1) - e4*sin(q1+q2)");
  EXPECT_EQ(entry(1, 3), "e2*cos(q1) + e4*cos(q1+q2)");
  EXPECT_EQ(entry(2, 3), "d3 + e5");
  EXPECT_EQ(entry(0, 0), "cos(q1+q2+q4)");
  EXPECT_EQ(entry(0, 1), "sin(q1+q2+q4)");
  EXPECT_EQ(entry(1, 0), "sin(q1+q2+q4)");
  EXPECT_EQ(entry(1, 1), "-cos(q1+q2+q4)");
  EXPECT_EQ(entry(2, 2), "-1");
  // Each joint's A_i is its factors: A1 = Rz(q1) ty(e2).
  EXPECT_EQ(symbolic::text(d.fk.joint[0].m[1][3], d.fk.names), "e2*cos(q1)");
}

}  // namespace
}  // namespace kinelab::test
