// The two conventions compared: the differences are found in the numbers (a and alpha one row
// down, d and theta in their rows, what the ends take up), and the frames' sentence is checked
// against the frames themselves at random q; a pair of tables that breaks the pattern is named row
// by row.
#include <gtest/gtest.h>

#include "convention_comparison.hpp"
#include "dh_conversion.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

bool says(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(ConventionComparison, APumaMovesItsNormalsOneRowDownAndKeepsDAndTheta) {
  const std::vector<std::string> d = compareConventions(loadRobot("puma560")).differences;
  EXPECT_TRUE(says(d, "the standard frame i is the modified frame i moved a_i along x_i and turned alpha_i"))
      << joined(d);
  EXPECT_TRUE(says(d, "alpha1 = 90° in row 2; a2 = 0.4318 m in row 3; a3 = 0.0203 m, alpha3 = -90° in row 4"))
      << joined(d);
  EXPECT_TRUE(says(d, "d and theta stay in their rows")) << joined(d);
  EXPECT_FALSE(says(d, "takes it up")) << "the Puma's ends have no normal to take up: " << joined(d);
}

// The sentence the panel shows, checked on the frames: standard frame i = modified frame i, then
// a_i along x_i and alpha_i about it, at random q (frames 1..n-1; frame n's x is the tool's choice).
TEST(ConventionComparison, TheStandardFrameIsTheModifiedOneMovedAlongAndTurnedAboutX) {
  std::mt19937_64 rng(3);
  for (const char* name : {"puma560", "stanford", "seed-scara", "panda"}) {
    const ConventionComparison c = compareConventions(loadRobot(name));
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(c.standard, rng);
      const FrameSet s = linkFrames(c.standard, q), m = linkFrames(c.modified, q);
      for (std::size_t i = 1; i + 1 < s.link.size(); ++i) {
        const DhRow& row = c.standard.dh()->rows[i - 1];
        const Eigen::Isometry3d moved =
            m.link[i] * Eigen::Translation3d(row.a, 0, 0) * Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX());
        EXPECT_TRUE(moved.isApprox(s.link[i], 1e-9)) << name << " frame " << i;
      }
    }
  }
}

TEST(ConventionComparison, WhatTheEndsTakeUpIsNamed) {
  EXPECT_TRUE(says(compareConventions(loadRobot("planar-2r")).differences,
                   "the standard row 2's a2 = 1 m has no modified row: the modified table's tool takes it up"));
  const Robot modified = withOtherDhConvention(loadRobot("seed-scara"));
  DhTable table = *modified.dh();
  table.rows[0].a = 0.1;
  const Robot shifted = Robot::fromDh({"shifted", "", modified.base(), modified.tool(), {}}, modified.joints(), table);
  EXPECT_TRUE(says(compareConventions(shifted).differences,
                   "the modified row 1's a0 = 0.1 m has no standard row: the standard table's base takes it up"));
}

TEST(ConventionComparison, TablesThatChoseOtherwiseAreNamedRowByRow) {
  const Robot standard = loadRobot("puma560"), modified = withOtherDhConvention(standard);
  DhTable table = *modified.dh();
  table.rows[2].d = 0.2;
  table.rows[2].a = 0.4;
  const std::vector<std::string> d = conventionDifferences(
      standard, Robot::fromDh({"other", "", modified.base(), modified.tool(), {}}, modified.joints(), table));
  EXPECT_TRUE(says(d, "row 2: the standard a2 = 0.4318 m, alpha2 = 0°, but the modified row 3 has 0.4 m and 0°"))
      << joined(d);
  EXPECT_TRUE(says(d, "row 3: d3 is 0.15005 m in the standard table, 0.2 m in the modified")) << joined(d);
  EXPECT_FALSE(says(d, "d and theta stay in their rows")) << joined(d);
  EXPECT_THROW(conventionDifferences(standard, standard), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
