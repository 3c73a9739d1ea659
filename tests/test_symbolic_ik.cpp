// The closed-form IK formulas' form: the seed SCARA's are eq. 1.26 as ERRATA 5 corrects it (atan2,
// both elbows) with its own numbers; the Puma's are the wrist centre and the subproblems; robots
// without formulas say why. (Their values against
// `kinelab ik` are checked through SymPy in tests/symbolic/check_derive.py.)
#include <gtest/gtest.h>

#include "derivation.hpp"
#include "formula_vector.hpp"
#include "ik_formulas.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

TEST(SymbolicIk, TheSeedScarasFormulasAreEquation126WithAtan2AndBothElbows) {
  const Robot robot = loadRobot("seed-scara");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  ASSERT_EQ(ik.stages.size(), 2u);
  const std::vector<symbolic::IkDefinition>& elbow = ik.stages[0].definitions;
  ASSERT_EQ(elbow.size(), 2u);
  EXPECT_EQ(elbow[0].value.python, "(px**2 + py**2 - 0.5**2 - 0.5**2)/(2*0.5*0.5)");
  EXPECT_EQ(elbow[1].value.python, "sigma*sqrt(1 - c2**2)");
  EXPECT_EQ(elbow[1].value.latex, "\\sigma \\sqrt{1 - c_{2}^{2}}");
  ASSERT_EQ(ik.branches.size(), 2u);
  EXPECT_EQ(ik.branches[0].name, "elbow q2 < 0");  // the seed path's branch
  EXPECT_EQ(ik.branches[0].signs[0].value.python, "-1");
  EXPECT_EQ(ik.branches[1].signs[0].value.python, "1");
  const std::vector<symbolic::IkDefinition>& joints = ik.stages[1].definitions;
  ASSERT_EQ(joints.size(), 4u);
  // ERRATA 5: theta1 has the atan2(a2 s2, a1 + a2 c2) term that fig. 1.16's printout lacks, and
  // d3 = pz (z = d0 + d3 with d0 = 0), not the printout's 1 - pz (ERRATA 3: another robot).
  EXPECT_EQ(joints[0].value.python, "atan2(py, px) - atan2(0.5*s2, 0.5 + 0.5*c2)");
  EXPECT_EQ(joints[1].value.python, "atan2(s2, c2)");
  EXPECT_EQ(joints[2].value.python, "pz");
  EXPECT_EQ(joints[3].value.python, "phi - q1 - q2");
  EXPECT_EQ(joints[3].value.latex, "\\phi - q_{1} - q_{2}");
  // each branch's q in the targets alone, the sign chosen
  EXPECT_TRUE(ik.q_in_targets);
  EXPECT_EQ(ik.branches[0].q[1].python,
            "atan2(-sqrt(1 - ((px**2 + py**2 - 0.5**2 - 0.5**2)/(2*0.5*0.5))**2), "
            "(px**2 + py**2 - 0.5**2 - 0.5**2)/(2*0.5*0.5))");
}

TEST(SymbolicIk, ThePumasFormulasAreTheWristCentreThenTheSubproblems) {
  const Robot robot = loadRobot("puma560");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  EXPECT_CONTAINS(ik.solver, "spherical wrist");
  ASSERT_EQ(ik.stages.size(), 7u);
  EXPECT_CONTAINS(ik.stages[0].title, "wrist centre");
  EXPECT_CONTAINS(ik.stages[1].title, "joint 3: subproblem 3");
  EXPECT_CONTAINS(ik.stages[2].title, "joints 1 and 2: subproblem 2");
  EXPECT_CONTAINS(ik.stages[4].title, "joints 4 and 5: subproblem 2");
  EXPECT_CONTAINS(ik.stages[6].title, "joint 6: subproblem 1");
  // the Puma's axes lie along the base axes: turning back by joint 1 is one rotation about z
  EXPECT_EQ(ik.stages[3].definitions[0].value.python, "cos(q1)*r13 + sin(q1)*r23");
  EXPECT_EQ(ik.stages[3].definitions[0].latex, "t^{(1)}_{x}");
  // joint 3 from kappa, with the elbow's sign; eight branches, one per choice of three signs
  EXPECT_EQ(ik.stages[1].definitions[1].name, "q3");
  EXPECT_CONTAINS(ik.stages[1].definitions[1].value.python, "sigma_e*acos(kappa)");
  ASSERT_EQ(ik.branches.size(), 8u);
  EXPECT_EQ(ik.branches[0].name, "elbow -, shoulder +, wrist +");
  EXPECT_FALSE(ik.q_in_targets);
  EXPECT_EQ(ik.branches[0].q[2].python, ik.stages[1].definitions[1].value.python);
}

TEST(SymbolicIk, TheStanfordArmsSlidingJointIsAQuadraticItsRootsExtendedAndReversed) {
  const Robot robot = loadRobot("stanford");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  ASSERT_EQ(ik.stages.size(), 7u);
  ASSERT_EQ(ik.stages[1].definitions.size(), 1u);
  EXPECT_EQ(ik.stages[1].definitions[0].name, "d3");
  EXPECT_CONTAINS(ik.stages[1].definitions[0].value.python, "sigma_e*sqrt(delta_sq");
  ASSERT_EQ(ik.branches.size(), 8u);
  EXPECT_EQ(ik.branches[0].name, "reversed, shoulder +, wrist +");
  EXPECT_EQ(ik.branches[4].name, "extended, shoulder +, wrist +");
}

TEST(SymbolicIk, SignsCancelAndAxisAlignedNumbersFold) {
  using symbolic::Formula;
  const Formula x = Formula::symbol("x", "x"), y = Formula::symbol("y", "y");
  EXPECT_EQ((-(-x)).python, "x");
  EXPECT_EQ((x + (-y)).python, "x - y");
  EXPECT_EQ((x - (-y)).python, "x + y");
  EXPECT_EQ(((-x) * y).python, "-x*y");
  EXPECT_EQ(symbolic::squared(-x).python, "x**2");
  EXPECT_EQ((x + Formula::number(-0.5)).python, "x - 0.5");
  // numbers among the terms add into one, where the first stands
  EXPECT_EQ(symbolic::combination({{2.0, Formula::number(0.25)}, {1.0, x}, {-1.0, Formula::number(1.0)}}).python,
            "-0.5 + x");
  // 1e-17 is rounding, not a term; -1 is a sign, not a factor
  EXPECT_EQ(symbolic::combination({{1e-17, x}, {-1.0, y}, {2.0, Formula::number(1.0)}}).python, "-y + 2");
  const symbolic::FormulaVector r = symbolic::vectorSymbols("r");
  EXPECT_EQ(symbolic::dot(Eigen::Vector3d(0, 6e-17, 1), r).python, "rz");
  EXPECT_EQ(symbolic::angleOnto(Eigen::Vector3d::UnitZ(), symbolic::vectorSymbols("a"), r).python,
            "atan2(ax*ry - ay*rx, ax*rx + ay*ry)");
}

TEST(SymbolicIk, AJointNamedLikeAnIkQuantityIsRenamedInTheFormulas) {
  for (const char* name : {"r11", "kappa", "t1x", "sigma_e", "wz", "phi"})
    EXPECT_TRUE(symbolic::isIkSymbol(name)) << name;
  for (const char* name : {"q1", "r14", "t3x", "shoulder_pan_joint"}) EXPECT_FALSE(symbolic::isIkSymbol(name)) << name;
  EXPECT_EQ(symbolic::pythonSymbol("r11"), "r11_");
  EXPECT_EQ(symbolic::pythonSymbol("kappa"), "kappa_");
}

TEST(SymbolicIk, ARobotWithoutFormulasSaysWhy) {
  const Robot robot = loadRobot("panda");
  const symbolic::IkFormulas ik = symbolic::ikFormulas(robot, robot.jointNames());
  EXPECT_TRUE(ik.solver.empty());
  EXPECT_CONTAINS(ik.why_none, "no closed-form IK formulas for panda: not SCARA-shaped");
  EXPECT_CONTAINS(ik.why_none, "not a spherical-wrist arm: needs 6 joints, has 7");
}

}  // namespace
}  // namespace kinelab::test
