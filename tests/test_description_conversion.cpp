// Converting descriptions: a D-H table derived by common normals, and a robot's elementary
// transforms or screws as its primary description, have the source's FK on 1000 configurations to
// 1e-10, and every visual is drawn where it was. UR5's and the seed SCARA's derived tables are
// their published ones (up to the direction of x, which the construction takes from axis i to i+1).
#include <gtest/gtest.h>

#include "angles.hpp"
#include "description_conversion.hpp"
#include "fk_comparison.hpp"
#include "forward_kinematics.hpp"
#include "robot_comparison.hpp"
#include "robot_library.hpp"

namespace kinelab::test {
namespace {

/// The robot as elementary transforms, so that the derivation cannot lean on a table it already has.
Robot withoutTable(const Robot& robot) {
  return withPrimaryDescription(robot, DescriptionKind::ElementaryTransforms).robot;
}

std::vector<std::string> sources() {
  std::vector<std::string> names = presetNames();
  for (const char* file :
       {"seed-scara.urdf", "panda.urdf", "ur5-like.urdf", "seed-scara-screws.yaml", "scara-modified-dh.yaml"})
    names.push_back(dataFile(file));
  return names;
}

TEST(DescriptionConversion, EveryDescriptionOfEveryTestRobotHasTheSameFkAndPicture) {
  for (const std::string& name : sources()) {
    const Robot robot = loadRobot(name);
    const Robot ets = withoutTable(robot);
    EXPECT_EQ(ets.primary(), DescriptionKind::ElementaryTransforms);
    expectSameRobot(robot, ets, name + " as ETS");
    const Robot screws = withPrimaryDescription(robot, DescriptionKind::Screws).robot;
    EXPECT_EQ(screws.primary(), DescriptionKind::Screws);
    expectSameRobot(robot, screws, name + " as screws");
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
      const DerivedRobot derived = derivedDhRobot(ets, convention);
      ASSERT_TRUE(derived.robot.dh().has_value());
      EXPECT_EQ(derived.robot.dh()->convention, convention);
      EXPECT_FALSE(derived.choices.empty()) << "frames 0 and n are always a choice";
      expectSameRobot(robot, derived.robot, name + " as D-H " + dhConventionName(convention));
    }
  }
}

TEST(DescriptionConversion, TheUr5UrdfGivesBackItsPublishedTable) {
  // UR's table has a2, a3 < 0 with theta = 0: the common normals point the other way, so the
  // derivation's a >= 0 comes with x turned by 180 deg (theta = 180 deg), which then flips alpha5.
  const DerivedRobot derived = derivedDhRobot(loadRobot(dataFile("ur5-like.urdf")), DhConvention::Standard);
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  const std::vector<DhRow>& rows = derived.robot.dh()->rows;
  const double theta[6] = {0, kPi, 0, kPi, kPi, kPi};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(rows[i].d, d[i], 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].a, std::abs(a[i]), 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].alpha, i == 4 ? -alpha[i] : alpha[i], 1e-12) << "row " << i + 1;
    EXPECT_NEAR(std::abs(rows[i].theta), theta[i], 1e-12) << "row " << i + 1;
  }
  ASSERT_EQ(derived.choices.size(), 7u);
  EXPECT_EQ(derived.choices[1], "row 1: axes 1 and 2 meet: x1 = z0 x z1");
  EXPECT_EQ(derived.choices[2], "row 2: axes 2 and 3 are parallel: x2 is their common normal through O1 (d2 = 0)");
}

TEST(DescriptionConversion, TheZeroOffsetRuleGivesUrsPublishedTableFromTheUr5Urdf) {
  // UR's datasheet: d = (0.089159, 0, 0, 0.10915, 0.09465, 0.0823), a = (0, -0.425, -0.39225, 0, 0, 0),
  // alpha = (90, 0, 0, 90, -90, 0) deg, every theta offset 0.
  const Robot urdf = loadRobot(dataFile("ur5-like.urdf"));
  const DerivedRobot derived = derivedDhRobot(urdf, DhConvention::Standard, DhSignRule::ZeroOffsets);
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  const std::vector<DhRow>& rows = derived.robot.dh()->rows;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(rows[i].d, d[i], 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].a, a[i], 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].alpha, alpha[i], 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].theta, 0.0, 1e-12) << "row " << i + 1;
  }
  EXPECT_NE(derived.choices.back().find("keeps theta_i's offset at 0"), std::string::npos) << derived.choices.back();
  // The same robot: the tool agrees with the URDF's everywhere.
  const FkDifference difference = largestFkDifference(urdf, derived.robot, 200, 3);
  EXPECT_LT(difference.position, 1e-12);
  EXPECT_LT(difference.rotation, 1e-12);
}

TEST(DescriptionConversion, ParallelAxesTakeTheNormalThroughThePreviousOrigin) {
  // The seed SCARA: axes 1, 2, 3 and 4 are all vertical, 3 and 4 on one line. Its derived table,
  // base and tool are the seed's own.
  const Robot seed = loadRobot("seed-scara");
  const DerivedRobot derived = derivedDhRobot(withoutTable(seed), DhConvention::Standard);
  ASSERT_EQ(derived.choices.size(), 5u);
  EXPECT_EQ(derived.choices[1], "row 1: axes 1 and 2 are parallel: x1 is their common normal through O0 (d1 = 0)");
  EXPECT_EQ(derived.choices[3], "row 3: axes 3 and 4 coincide: x3 = x2 at q = 0");
  const std::vector<DhRow>& rows = derived.robot.dh()->rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& expected = seed.dh()->rows[i];
    EXPECT_NEAR(rows[i].a, expected.a, 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].alpha, expected.alpha, 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].d, expected.d, 1e-12) << "row " << i + 1;
    EXPECT_NEAR(rows[i].theta, expected.theta, 1e-12) << "row " << i + 1;
  }
  EXPECT_TRUE(matricesNear(derived.robot.tool().matrix(), seed.tool().matrix(), 1e-12));
  EXPECT_TRUE(matricesNear(derived.robot.base().matrix(), seed.base().matrix(), 1e-12));
}

}  // namespace
}  // namespace kinelab::test
