// The derived Jacobian against numbers: every preset's and test URDF's symbolic geometric Jacobian
// equals the numeric one (itself checked against KDL and finite differences) at 1000
// configurations; the task determinant has the textbook forms (a1 a2 sin q2 for the SCARA and the
// planar arm, a factor sin q5 for the Puma's wrist); kept names are checked.
#include <gtest/gtest.h>

#include <random>

#include "derivation.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

using symbolic::Derivation;
using symbolic::DerivationRequest;
using symbolic::derive;

/// The Jacobian's entries as shown (angle sums written), evaluated.
class ShownJacobian {
 public:
  explicit ShownJacobian(const symbolic::SymbolicJacobian& J) : columns_(static_cast<int>(J.columns.size())) {
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < columns_; ++c) entries_.push_back(J.entry(r, c).withAngleSums());
  }
  Eigen::MatrixXd evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const {
    Eigen::MatrixXd out(6, columns_);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < columns_; ++c)
        out(r, c) = entries_[static_cast<std::size_t>(r * columns_ + c)].evaluate(q, parameters);
    return out;
  }

 private:
  int columns_;
  std::vector<symbolic::Polynomial> entries_;
};

TEST(SymbolicJacobian, EveryPresetsAndTestUrdfsJacobianIsTheNumericOneAtAThousandConfigurations) {
  std::mt19937_64 random(12);
  for (const std::string& name :
       {std::string("seed-scara"), std::string("planar-2r"), std::string("puma560"), std::string("stanford"),
        std::string("panda"), dataFile("ur5-like.urdf"), dataFile("panda.urdf"), dataFile("seed-scara.urdf")}) {
    const Robot robot = loadRobot(name);
    // the robot's own description (a URDF's: elementary transforms), then through a D-H table
    // (derived for a URDF) and as screws
    const Derivation d = derive(robot, DerivationRequest{}.withoutDeterminant());
    const Derivation dh =
        derive(robot, DerivationRequest{}.withoutDeterminant().as(DescriptionKind::DenavitHartenberg));
    const Derivation screws = derive(robot, DerivationRequest{}.withoutDeterminant().as(DescriptionKind::Screws));
    const ShownJacobian J(d.jacobian), J_dh(dh.jacobian), J_screws(screws.jacobian);
    EXPECT_EQ(dh.derived_table, !robot.dh().has_value()) << name;
    for (int k = 0; k < 1000; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, random);
      const std::vector<double> values(q.data(), q.data() + q.size());
      // 1e-12: sums of a few dozen products of unit sines and lengths under 1 m
      const Matrix6Xd expected = geometricJacobian(robot, q);
      ASSERT_TRUE(matricesNear(J.evaluate(values, {}), expected, 1e-12)) << name << " at " << q.transpose();
      ASSERT_TRUE(matricesNear(J_dh.evaluate(values, {}), expected, 1e-12)) << name << " (D-H)";
      ASSERT_TRUE(matricesNear(J_screws.evaluate(values, {}), expected, 1e-12)) << name << " (screws)";
      ASSERT_TRUE(matricesNear(d.fk.tool.evaluate(values, {}), forwardKinematics(robot, q).matrix(), 1e-12)) << name;
    }
  }
}

TEST(SymbolicJacobian, KeptParametersGiveTheSameJacobianAtTheRobotsValues) {
  std::mt19937_64 random(13);
  for (const char* name : {"seed-scara", "puma560", "stanford"}) {
    const Robot robot = loadRobot(name);
    const Derivation d = derive(robot, DerivationRequest{}.keepingAll().withoutDeterminant());
    ASSERT_FALSE(d.fk.names.parameters.empty()) << name;
    const ShownJacobian J(d.jacobian);
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, random);
      const std::vector<double> values(q.data(), q.data() + q.size());
      ASSERT_TRUE(matricesNear(J.evaluate(values, d.fk.parameter_values), geometricJacobian(robot, q), 1e-12)) << name;
    }
  }
}

std::string determinantText(const Derivation& d) { return symbolic::text(d.determinant.value, d.fk.names); }

TEST(SymbolicJacobian, TheScarasTaskDeterminantIsA1A2SinQ2) {
  // The report's singularity discussion: rows vx vy vz wz (wx and wy are identically zero).
  const Derivation d = derive(loadRobot("seed-scara"), DerivationRequest{}.keeping({"a1", "a2"}));
  ASSERT_EQ(d.determinant.rows, (std::vector<int>{0, 1, 2, 5}));
  EXPECT_EQ(determinantText(d), "a1*a2*sin(q2)");
  EXPECT_EQ(symbolic::singularSetText(d.determinant, d.fk.names), "a1 = 0 or a2 = 0 or sin(q2) = 0");
  // The Jacobian's columns as eq. 3.12-3.21 write them, with the symbols kept.
  EXPECT_EQ(symbolic::text(d.jacobian.entry(0, 0).withAngleSums(), d.fk.names), "-a1*sin(q1) - a2*sin(q1+q2)");
  EXPECT_EQ(symbolic::text(d.jacobian.entry(1, 1).withAngleSums(), d.fk.names), "a2*cos(q1+q2)");
  EXPECT_EQ(symbolic::text(d.jacobian.entry(2, 2), d.fk.names), "1");  // the slide's column: z2 over 0
  for (int c = 0; c < 4; ++c) EXPECT_EQ(symbolic::text(d.jacobian.entry(5, c), d.fk.names), c == 2 ? "0" : "1");
  // The planar arm: rows vx vy only.
  const Derivation planar = derive(loadRobot("planar-2r"));
  ASSERT_EQ(planar.determinant.rows, (std::vector<int>{0, 1}));
  EXPECT_EQ(determinantText(planar), "sin(q2)");
}

TEST(SymbolicJacobian, ThePumasDeterminantHasTheWristFactorAndThePandaHasNoSquareBlock) {
  const Derivation puma = derive(loadRobot("puma560"));
  ASSERT_EQ(puma.determinant.rows.size(), 6u);
  ASSERT_EQ(puma.determinant.factored.factors.size(), 1u) << determinantText(puma);
  EXPECT_EQ(symbolic::factorText(puma.determinant.factored.factors[0].first, puma.fk.names), "sin(q5)");
  EXPECT_CONTAINS(symbolic::singularSetText(puma.determinant, puma.fk.names), "sin(q5) = 0 or ");
  // The determinant's value against the numeric Jacobian's.
  std::mt19937_64 random(14);
  const Robot robot = loadRobot("puma560");
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = randomConfiguration(robot, random);
    const std::vector<double> values(q.data(), q.data() + q.size());
    ASSERT_NEAR(puma.determinant.value.evaluate(values, {}), geometricJacobian(robot, q).determinant(), 1e-12);
  }
  const Derivation panda = derive(loadRobot("panda"));
  EXPECT_TRUE(panda.determinant.rows.empty());
  EXPECT_CONTAINS(panda.determinant.why_none, "redundant");
}

TEST(SymbolicJacobian, TheAnalyticalJacobiansAreTheNumericOnesAndTheScarasZyzIsUndefinedEverywhere) {
  std::mt19937_64 random(17);
  DerivationRequest request;
  request.analytical = true;
  for (const char* name : {"seed-scara", "puma560", "stanford", "panda"}) {
    const Robot robot = loadRobot(name);
    const Derivation d = derive(robot, request);
    for (const symbolic::SymbolicAnalyticalJacobian* A : {&*d.zyz, &*d.rpy}) {
      int compared = 0;
      for (int k = 0; k < 200; ++k) {
        const Eigen::VectorXd q = randomConfiguration(robot, random);
        const AnalyticalJacobian expected = analyticalJacobian(robot, q, A->convention);
        if (!expected.defined) continue;
        std::vector<double> values(q.data(), q.data() + q.size()), parameters = d.fk.parameter_values;
        for (int i = 0; i < 3; ++i) parameters.push_back(expected.angles[i]);
        for (int c = 0; c < robot.dof(); ++c)
          for (int i = 0; i < 3; ++i) {
            const double rate =
                A->rates[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)].evaluate(values, parameters);
            // 1e-9: a rate near the singular set divides by a small det T
            ASSERT_NEAR(rate, expected.J(3 + i, c), 1e-9 * (1.0 + std::abs(expected.J(3 + i, c)))) << name;
          }
        ++compared;
      }
      EXPECT_EQ(compared > 0, !A->undefined_everywhere) << name << ": " << A->singular;
    }
  }
  const Derivation scara = derive(loadRobot("seed-scara"), request);
  EXPECT_TRUE(scara.zyz->undefined_everywhere);
  EXPECT_CONTAINS(scara.zyz->singular, "undefined everywhere: the tool's R33 = -1 at every q, so theta = pi");
  EXPECT_FALSE(scara.rpy->undefined_everywhere);
  // ERRATA 8: the tool's one angle about the vertical turns at q1' + q2' + q4'.
  for (int c = 0; c < 4; ++c) {
    const symbolic::Quotient& yaw = scara.rpy->rates[static_cast<std::size_t>(c)][2];
    EXPECT_EQ(symbolic::text(yaw.numerator, scara.rpy->names), c == 2 ? "0" : "1") << c;
    EXPECT_TRUE(yaw.denominator.isConstant()) << c;
  }
  EXPECT_EQ(symbolic::text(scara.zyz->determinant, scara.zyz->names), "-sin(theta)");
  EXPECT_EQ(symbolic::text(scara.rpy->determinant, scara.rpy->names), "cos(pitch)");
  const Derivation puma = derive(loadRobot("puma560"), request);
  EXPECT_FALSE(puma.zyz->undefined_everywhere);
  EXPECT_CONTAINS(puma.zyz->singular, "sin(theta) = 0");
}

TEST(SymbolicJacobian, KeptNamesAreCheckedAndJointNamesBecomeSympySymbols) {
  const Robot scara = loadRobot("seed-scara");
  try {
    derive(scara, DerivationRequest{}.keeping({"a7"}));
    ADD_FAILURE() << "a7 was kept on a four-row table";
  } catch (const std::invalid_argument& e) {
    EXPECT_CONTAINS(e.what(), "'a7' is not one of seed-scara's parameters (a1 alpha1 d1 theta1 a2");
  }
  try {
    derive(scara, DerivationRequest{}.keeping({"d3"}));
    ADD_FAILURE() << "d3, the slide's variable, was kept as a parameter";
  } catch (const std::invalid_argument& e) {
    EXPECT_CONTAINS(e.what(), "'d3' is seed-scara's joint variable");
  }
  const Derivation all = derive(scara, DerivationRequest{}.keepingAll());
  ASSERT_EQ(all.not_kept.size(), 1u);
  EXPECT_CONTAINS(all.not_kept[0], "d3");
  // The modified convention numbers a and alpha with the row before.
  EXPECT_EQ(symbolic::parameterNames(loadRobot("panda"), DescriptionKind::DenavitHartenberg)[0], "a0");
  EXPECT_EQ(symbolic::pythonSymbol("joint-1"), "joint_1");
  EXPECT_EQ(symbolic::pythonSymbol("2nd"), "q_2nd");
  EXPECT_EQ(symbolic::pythonSymbol("lambda"), "lambda_");
  EXPECT_EQ(symbolic::pythonSymbol("shoulder_pan_joint"), "shoulder_pan_joint");
  EXPECT_EQ(symbolic::pythonSymbol("yaw"), "yaw_");  // the Euler angle's symbol
  EXPECT_EQ(symbolic::pythonSymbol("u2"), "u2_");    // a named sum's
  EXPECT_EQ(symbolic::pythonSymbol("u"), "u");
}

TEST(SymbolicJacobian, ThePumasPoseNamesItsRepeatedSums) {
  // The structure of the Puma's textbook FK: n = c6 u1 - s6 u3, s = -s6 u1 - c6 u3, the arm's
  // reach term u4 shared by px and py. (check_derive.py substitutes the names back through SymPy.)
  const Derivation puma = derive(loadRobot("puma560"));
  std::vector<symbolic::Polynomial> entries;
  for (const auto& row : puma.fk.tool.m)
    for (const symbolic::Polynomial& p : row) entries.push_back(p.withAngleSums());
  const symbolic::NamedText named = symbolic::textWithNamedSums(entries, puma.fk.names);
  ASSERT_EQ(named.definitions.size(), 8u);
  EXPECT_EQ(named.entries[0], "cos(q6)*u1 - sin(q6)*u3");
  EXPECT_EQ(named.entries[1], "-sin(q6)*u1 - cos(q6)*u3");
  EXPECT_EQ(named.entries[3], "cos(q1)*u4 + 0.15005*sin(q1)");
  EXPECT_EQ(named.definitions[3].second, "0.4318*cos(q2) + 0.0203*cos(q2+q3) - 0.4318*sin(q2+q3)");
  // Short results name nothing.
  const Derivation scara = derive(loadRobot("seed-scara"));
  EXPECT_TRUE(symbolic::textWithNamedSums({scara.fk.tool.m[0][3].withAngleSums()}, scara.fk.names).definitions.empty());
}

TEST(SymbolicJacobian, LatexNamesGreekLettersAndSubscripts) {
  const Derivation d = derive(loadRobot("seed-scara"), DerivationRequest{}.keeping({"a1", "a2"}));
  EXPECT_EQ(symbolic::text(d.jacobian.entry(0, 0).withAngleSums(), d.fk.names, symbolic::Notation::Latex),
            "-a_{1} \\sin q_{1} - a_{2} \\sin(q_{1}+q_{2})");
  EXPECT_EQ(symbolic::latexSymbol("alpha2"), "\\alpha_{2}");
  EXPECT_EQ(symbolic::latexSymbol("theta4"), "\\theta_{4}");
  EXPECT_EQ(symbolic::latexSymbol("shoulder_pan_joint"), "\\mathrm{shoulder\\_pan\\_joint}");
}

}  // namespace
}  // namespace kinelab::test
