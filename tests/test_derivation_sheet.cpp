// The Derivation pane's sheet, without a window: its steps in reading order with the seed report's
// printouts, its matrices at a q against the numerical kinematics, the joint each symbol names,
// a bad choice said rather than thrown, and the worker that derives off the frame.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>
#include <regex>

#include "derivation_worker.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "random_configuration.hpp"
#include "robot_library.hpp"

namespace kinelab {
namespace {

DerivationQuery queryFor(const std::string& robot, std::vector<std::string> keep = {}) {
  return {std::make_shared<const SceneDocument>(loadDocument(robot)), std::move(keep), std::nullopt, false};
}

/// The numbers right of the = sign (a matrix's row by row).
std::vector<double> numbersOf(const std::string& latex) {
  const std::string matrix = latex.substr(latex.find(" = "));
  std::vector<double> out;
  const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  for (auto it = std::sregex_iterator(matrix.begin(), matrix.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

/// The rows of J the determinant is of (vx vy vz wz for the SCARA).
Eigen::MatrixXd taskBlock(const Eigen::MatrixXd& J, const std::vector<int>& rows) {
  Eigen::MatrixXd block(static_cast<Eigen::Index>(rows.size()), J.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) block.row(static_cast<Eigen::Index>(i)) = J.row(rows[i]);
  return block;
}

std::size_t stepOf(const DerivationSheet& sheet, StepKind kind) {
  for (std::size_t k = 0; k < sheet.steps.size(); ++k)
    if (sheet.steps[k].kind == kind) return k;
  throw std::runtime_error("no such step");
}

TEST(DerivationSheet, TheSeedScarasStepsComeInReadingOrderWithTheReportsPrintouts) {
  const DerivationSheet sheet = deriveSheet(queryFor("seed-scara"));
  ASSERT_TRUE(sheet.problem.empty()) << sheet.problem;
  std::vector<StepKind> kinds;
  for (const DerivationStep& s : sheet.steps) kinds.push_back(s.kind);
  const std::vector<StepKind> start{StepKind::JointTransform, StepKind::Cumulative, StepKind::JointTransform,
                                    StepKind::Cumulative};
  EXPECT_TRUE(std::equal(start.begin(), start.end(), kinds.begin()));
  EXPECT_EQ(sheet.steps[2].joint, 1);
  const std::size_t det = stepOf(sheet, StepKind::Determinant);
  EXPECT_EQ(sheet.steps[det].note, "singular where sin(q2) = 0");
  // Eq. 3.22's slip right after the Jacobian, and fig. 1.16's printout after the IK.
  ASSERT_EQ(kinds[det + 1], StepKind::ReportNote);
  EXPECT_NE(sheet.steps[det + 1].note.find("[1 1 0 1]"), std::string::npos) << sheet.steps[det + 1].note;
  EXPECT_EQ(kinds.back(), StepKind::ReportNote);
  EXPECT_NE(sheet.steps.back().latex.find("d_{3} &= 1 - p_{z}"), std::string::npos);
  EXPECT_NE(sheet.steps.back().note.find("atan2(a2 s2, a1 + a2 c2)"), std::string::npos);
  for (std::size_t k = 0; k < sheet.steps.size(); ++k) EXPECT_FALSE(sheet.formulas[k].empty()) << sheet.steps[k].title;
  // Another robot has no report to compare with.
  const DerivationSheet puma = deriveSheet(queryFor("puma560"));
  for (const DerivationStep& s : puma.steps) EXPECT_NE(s.kind, StepKind::ReportNote);
}

// "substitute q": the symbolic T and J evaluated at q are the numerical kinematics' own (to the
// four decimals shown), for a D-H table, elementary transforms and a URDF.
TEST(DerivationSheet, SubstitutedMatricesAreTheNumericalPoseAndJacobian) {
  std::mt19937_64 random(11);
  for (const std::string& robot :
       {std::string("seed-scara"), std::string("puma560"), std::string(KINELAB_TEST_DATA) + "/ur5-like.urdf"}) {
    SCOPED_TRACE(robot);
    const DerivationSheet sheet = deriveSheet(queryFor(robot));
    const Robot& r = sheet.query.document->robot;
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(r, random);
      const std::vector<double> T = numbersOf(*substitutedLatex(sheet, stepOf(sheet, StepKind::Tool), q));
      const Eigen::Matrix4d fk = forwardKinematics(r, q).matrix();
      ASSERT_EQ(T.size(), 16u);
      for (int i = 0; i < 16; ++i) EXPECT_NEAR(T[static_cast<std::size_t>(i)], fk(i / 4, i % 4), 5.1e-5);
      const std::vector<double> J = numbersOf(*substitutedLatex(sheet, stepOf(sheet, StepKind::Jacobian), q));
      const Eigen::MatrixXd geometric = geometricJacobian(r, q);
      ASSERT_EQ(J.size(), static_cast<std::size_t>(6 * r.dof()));
      for (int i = 0; i < 6 * r.dof(); ++i)
        EXPECT_NEAR(J[static_cast<std::size_t>(i)], geometric(i / r.dof(), i % r.dof()), 5.1e-5);
    }
    EXPECT_FALSE(substitutedLatex(sheet, stepOf(sheet, StepKind::Analytical), r.midConfiguration()));
    EXPECT_THROW(substitutedLatex(sheet, 0, Eigen::VectorXd::Zero(r.dof() + 1)), std::invalid_argument);
  }
}

// Every step's matrix at q against the numerical kinematics: A_i as T_0^{i-1} inverse times
// T_0^i, T_0^i as the link frames, J_i as the Jacobian's column, det J as the determinant of the
// task block; for a standard table (Puma), a modified one (Panda) and a derived table (--as dh).
TEST(DerivationSheet, EveryStepsMatrixAtQIsTheKinematicsOwn) {
  std::mt19937_64 random(5);
  for (const auto& [robot, as_dh] : {std::pair{std::string("puma560"), false},
                                     {std::string("panda"), false},
                                     {std::string(KINELAB_TEST_DATA) + "/ur5-like.urdf", true}}) {
    SCOPED_TRACE(robot);
    DerivationQuery query = queryFor(robot);
    if (as_dh) query.description = DescriptionKind::DenavitHartenberg;
    const DerivationSheet sheet = deriveSheet(query);
    const Robot& r = sheet.derivation->robot;  // the derived table's robot for --as dh
    const Eigen::VectorXd q = randomConfiguration(r, random);
    const FrameSet frames = linkFrames(r, q);
    const Eigen::MatrixXd J = geometricJacobian(r, q);
    for (std::size_t k = 0; k < sheet.steps.size(); ++k) {
      const DerivationStep& s = sheet.steps[k];
      const std::optional<std::string> latex = substitutedLatex(sheet, k, q);
      if (!latex) continue;
      const std::vector<double> got = numbersOf(*latex);
      Eigen::MatrixXd want;
      const auto j = static_cast<std::size_t>(s.joint);
      const Eigen::Isometry3d base_inverse = r.base().inverse();
      if (s.kind == StepKind::JointTransform)
        want = (frames.link[j].inverse() * frames.link[j + 1]).matrix();
      else if (s.kind == StepKind::Cumulative)
        want = (base_inverse * frames.link[j + 1]).matrix();
      else if (s.kind == StepKind::JacobianColumn)
        want = J.col(s.joint);
      else if (s.kind == StepKind::Determinant)
        want = Eigen::MatrixXd::Constant(1, 1, taskBlock(J, sheet.derivation->determinant.rows).determinant());
      else
        continue;  // T and J: the test above
      SCOPED_TRACE(s.title + ": " + *latex);
      ASSERT_EQ(got.size(), static_cast<std::size_t>(want.size()));
      for (Eigen::Index i = 0; i < want.size(); ++i)
        EXPECT_NEAR(got[static_cast<std::size_t>(i)], want(i / want.cols(), i % want.cols()), 5.1e-5);
    }
  }
}

TEST(DerivationSheet, AModifiedTablesAxisZkIsJointKs) {
  const DerivationSheet sheet = deriveSheet(queryFor(std::string(KINELAB_TEST_DATA) + "/scara-modified-dh.yaml"));
  ASSERT_EQ(sheet.derivation->fk.convention, DhConvention::Modified);
  EXPECT_EQ(jointOfSymbol(sheet, "z", "1", ""), 0);
  EXPECT_EQ(jointOfSymbol(sheet, "z", "0", ""), std::nullopt);
  EXPECT_EQ(jointOfSymbol(sheet, "a", "0", ""), 0) << "a0 and alpha0 are row 1's";
  EXPECT_EQ(jointOfSymbol(sheet, "α", "1", ""), 1);
}

TEST(DerivationSheet, EachIndexedSymbolNamesItsJoint) {
  DerivationQuery query = queryFor("puma560");
  query.abbreviate = true;
  const DerivationSheet sheet = deriveSheet(query);
  const auto joint = [&](const char* symbol, const char* sub, const char* sup = "") {
    return jointOfSymbol(sheet, symbol, sub, sup);
  };
  EXPECT_EQ(joint("q", "2"), 1);
  EXPECT_EQ(joint("a", "2"), 1);  // row 2 of the table
  EXPECT_EQ(joint("α", "3"), 2);
  EXPECT_EQ(joint("θ", "6"), 5);
  EXPECT_EQ(joint("A", "4"), 3);
  EXPECT_EQ(joint("J", "1"), 0);
  EXPECT_EQ(joint("T", "0", "3"), 2);
  EXPECT_EQ(joint("z", "0"), 0) << "a standard table's z0 is joint 1's axis";
  EXPECT_EQ(joint("c", "5"), 4);
  EXPECT_FALSE(joint("c", "23")) << "two joints";
  EXPECT_FALSE(joint("q", "7"));
  EXPECT_FALSE(joint("u", "1"));
  EXPECT_FALSE(joint("T", "1", "3"));
}

TEST(DerivationSheet, AURDFsJointsAreNumberedInTheFormulasWithALegend) {
  const DerivationSheet sheet = deriveSheet(queryFor(std::string(KINELAB_TEST_DATA) + "/ur5-like.urdf"));
  EXPECT_EQ(sheet.joint_names.front(), "q1");
  EXPECT_EQ(sheet.joint_legend.substr(0, 24), "q1 = shoulder_pan_joint,");
  EXPECT_EQ(sheet.steps.front().latex.find("shoulder"), std::string::npos);
  EXPECT_EQ(jointOfSymbol(sheet, "q", "3", ""), 2);
  EXPECT_TRUE(deriveSheet(queryFor("puma560")).joint_legend.empty()) << "q1 ... q6 are the Puma's own";
}

TEST(DerivationSheet, ABadChoiceIsSaidNotThrown) {
  // A name the table lacks (a row removed, the convention switched): said, and the sheet derived
  // without the kept names, so the pane still offers the parameters there are.
  const DerivationSheet sheet = deriveSheet(queryFor("seed-scara", {"a9"}));
  EXPECT_NE(sheet.problem.find("a9"), std::string::npos) << sheet.problem;
  EXPECT_NE(sheet.problem.find("shown with no parameter kept"), std::string::npos) << sheet.problem;
  EXPECT_FALSE(sheet.steps.empty());
  ASSERT_EQ(sheet.parameters.size(), 16u);
  for (const ParameterChoice& p : sheet.parameters) EXPECT_FALSE(p.kept) << p.name;
  // Names kept in one description and then another picked: screws keep none.
  DerivationQuery screws = queryFor("puma560", {"a2", "d4"});
  screws.description = DescriptionKind::Screws;
  EXPECT_NE(deriveSheet(screws).problem.find("shown with no parameter kept"), std::string::npos);
  const DerivationSheet kept = deriveSheet(queryFor("seed-scara", {"a1", "a2"}));
  EXPECT_EQ(kept.steps[stepOf(kept, StepKind::Determinant)].note, "singular where a1 = 0 or a2 = 0 or sin(q2) = 0");
  EXPECT_TRUE(kept.parameters[0].kept);
}

TEST(DerivationWorker, DerivesOffTheCallersThreadAndTheSameQueryOnce) {
  DerivationWorker worker;
  EXPECT_EQ(worker.latest(), nullptr);
  const DerivationQuery query = queryFor("seed-scara");
  worker.request(query);
  worker.wait();
  const std::shared_ptr<const DerivationSheet> first = worker.latest();
  ASSERT_NE(first, nullptr);
  EXPECT_FALSE(first->steps.empty());
  worker.request(query);  // the same robot and choices: nothing new to derive
  worker.wait();
  EXPECT_EQ(worker.latest(), first);
  DerivationQuery kept = query;
  kept.keep = {"a1"};
  worker.request(kept);
  worker.wait();
  EXPECT_NE(worker.latest(), first);
  EXPECT_EQ(worker.latest()->query.keep, kept.keep);
  EXPECT_FALSE(worker.busy());
  EXPECT_EQ(worker.counts().completed, 2);
}

// The Panda with every parameter kept takes seconds: a newer query stops it, and its sheet never
// replaces the newer one's.
TEST(DerivationWorker, ANewerQueryStopsALongDerivation) {
  DerivationWorker worker;
  DerivationQuery panda = queryFor("panda");
  const DerivationSheet names = deriveSheet(panda);
  for (const ParameterChoice& p : names.parameters) panda.keep.push_back(p.name);
  worker.request(panda);
  while (!worker.busy()) {
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // under way
  worker.request(queryFor("seed-scara"));
  worker.wait();
  EXPECT_EQ(worker.counts().cancelled, 1);
  EXPECT_EQ(worker.counts().completed, 1);
  EXPECT_EQ(worker.latest()->query.document->robot.name(), "seed-scara");
}

TEST(DerivationSheet, ASetCancelFlagStopsTheDerivation) {
  CancelFlag cancel{true};
  EXPECT_THROW(deriveSheet(queryFor("puma560"), &cancel), Cancelled);
  cancel = false;
  EXPECT_FALSE(deriveSheet(queryFor("puma560"), &cancel).steps.empty());
}

}  // namespace
}  // namespace kinelab
