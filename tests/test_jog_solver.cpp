// The Cartesian jog's numerical IK off the frame: the answer reaches the target it was asked for,
// the newest request wins, an unreachable target says why, and the app moves the arm only to an
// answer for the robot it shows.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app_state.hpp"
#include "forward_kinematics.hpp"
#include "jog_solver.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

std::shared_ptr<const SceneDocument> document(const std::string& subject) {
  return std::make_shared<const SceneDocument>(loadDocument(subject, {}));
}

/// The tool's pose at `q` on the document's robot: a target known to be reachable.
Eigen::Isometry3d toolAt(const SceneDocument& doc, const Eigen::VectorXd& q) { return forwardKinematics(doc.robot, q); }

TEST(JogSolver, TheAnswerReachesTheTargetAskedFor) {
  const auto puma = document("puma560");
  const Eigen::VectorXd mid = puma->robot.midConfiguration();
  Eigen::VectorXd q = mid;
  q[1] += 0.3;
  q[4] -= 0.4;
  JogSolver solver;
  solver.request(puma, toolAt(*puma, q), mid);
  const std::optional<JogAnswer> answer = solver.wait();
  ASSERT_TRUE(answer);
  EXPECT_FALSE(solver.busy());
  ASSERT_EQ(answer->ik.status, IkStatus::Solved) << answer->ik.reason;
  EXPECT_EQ(answer->robot_stamp, puma->stamps.robot);
  EXPECT_TRUE(matricesNear(toolAt(*puma, answer->ik.q).matrix(), toolAt(*puma, q).matrix(), 1e-6));
}

TEST(JogSolver, TheNewestRequestWinsAndAFarTargetSaysWhy) {
  const auto puma = document("puma560");
  const Eigen::VectorXd mid = puma->robot.midConfiguration();
  Eigen::Isometry3d far = toolAt(*puma, mid);
  far.translation() = Eigen::Vector3d(5.0, 0.0, 0.0);  // metres beyond the Puma's reach
  JogSolver solver;
  solver.request(puma, far, mid);
  solver.request(puma, far, mid);  // waits behind the first, and is the answer wait() returns
  const std::optional<JogAnswer> unreachable = solver.wait();
  ASSERT_TRUE(unreachable);
  EXPECT_NE(unreachable->ik.status, IkStatus::Solved);
  EXPECT_FALSE(unreachable->ik.reason.empty());

  const Eigen::Isometry3d near = toolAt(*puma, mid);
  solver.request(puma, far, mid);
  solver.request(puma, near, mid);
  const std::optional<JogAnswer> newest = solver.wait();
  ASSERT_TRUE(newest);
  EXPECT_TRUE(matricesNear(newest->target.matrix(), near.matrix(), 0.0)) << "the newest request's answer";
  EXPECT_EQ(newest->ik.status, IkStatus::Solved);
}

TEST(JogSolver, TheAppMovesTheArmToAnAnswerForTheRobotItShowsOnly) {
  AppState state;
  loadSubject(state, "puma560", 1.5);
  settle(state);
  ASSERT_TRUE(state.ready()) << state.status;
  const Eigen::VectorXd start = shownConfiguration(state);
  Eigen::VectorXd goal = start;
  goal[0] += 0.25;
  const Eigen::Isometry3d target = toolAt(*state.open.document, goal);
  state.panels.jog_solver.request(state.open.results->document, target, start);
  for (int frame = 0; frame < 2000 && state.panels.jog_solver.busy(); ++frame) {
    applyPending(state, 1.5);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  applyPending(state, 1.5);
  ASSERT_TRUE(state.view.jogging) << state.panels.ik_message;
  EXPECT_TRUE(matricesNear(toolAt(*state.open.document, state.view.pose).matrix(), target.matrix(), 1e-6));

  // An answer solved for an older robot (a D-H edit landed meanwhile) leaves the arm where it is.
  const Eigen::VectorXd shown = state.view.pose;
  const auto older = document("puma560");  // a fresh load: a robot stamp the app does not show
  state.panels.jog_solver.request(older, toolAt(*older, start), start);
  for (int frame = 0; frame < 2000 && state.panels.jog_solver.busy(); ++frame) {
    applyPending(state, 1.5);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  applyPending(state, 1.5);
  EXPECT_TRUE(matricesNear(state.view.pose, shown, 0.0));
}

}  // namespace
}  // namespace kinelab::test
