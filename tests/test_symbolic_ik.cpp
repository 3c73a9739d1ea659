// The closed-form IK formulas' form: the seed SCARA's are eq. 1.26 as ERRATA 5 corrects it (atan2,
// both elbows) with its own numbers; robots without formulas say why. (Their values against
// `kinelab ik` are checked through SymPy in tests/symbolic/check_derive.py.)
#include <gtest/gtest.h>

#include "ik_formulas.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

TEST(SymbolicIk, TheSeedScarasFormulasAreEquation126WithAtan2AndBothElbows) {
  const Robot robot = loadRobot("seed-scara");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  ASSERT_EQ(ik.named.size(), 1u);
  EXPECT_EQ(ik.named[0].second.python, "(px**2 + py**2 - 0.5**2 - 0.5**2)/(2*0.5*0.5)");
  ASSERT_EQ(ik.branches.size(), 2u);
  EXPECT_EQ(ik.branches[0].name, "elbow q2 < 0");  // the seed path's branch
  EXPECT_EQ(ik.branches[0].sine.second.python, "-sqrt(1 - c2**2)");
  EXPECT_EQ(ik.branches[1].sine.second.python, "sqrt(1 - c2**2)");
  const std::vector<symbolic::Formula>& steps = ik.branches[0].steps;
  ASSERT_EQ(steps.size(), 4u);
  // ERRATA 5: theta1 has the atan2(a2 s2, a1 + a2 c2) term that fig. 1.16's printout lacks, and
  // d3 = pz (z = d0 + d3 with d0 = 0), not the printout's 1 - pz (ERRATA 3: another robot).
  EXPECT_EQ(steps[0].python, "atan2(py, px) - atan2(0.5*s2, 0.5 + 0.5*c2)");
  EXPECT_EQ(steps[1].python, "atan2(s2, c2)");
  EXPECT_EQ(steps[2].python, "pz");
  EXPECT_EQ(steps[3].python, "phi - q1 - q2");
  EXPECT_EQ(steps[3].latex, "\\phi - q_{1} - q_{2}");
}

TEST(SymbolicIk, ARobotWithoutFormulasSaysWhy) {
  const Robot robot = loadRobot("puma560");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  EXPECT_TRUE(ik.solver.empty());
  EXPECT_CONTAINS(ik.why_none, "no closed-form IK formulas for puma560: not SCARA-shaped");
}

}  // namespace
}  // namespace kinelab::test
