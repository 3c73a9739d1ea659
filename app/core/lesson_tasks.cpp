// The checks of the students' tasks, each from the robot and the task alone.
#include "lesson_tasks.hpp"

#include <cmath>
#include <cstdio>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "ik_branches.hpp"

namespace kinelab {
namespace {

constexpr double kLengthSlack = 1e-3;          // m: a table's lengths written to the millimetre
constexpr double kAngleSlack = degToRad(0.5);  // its angles to the half degree

bool sameAngle(double a, double b) { return angleApart(a, b) <= kAngleSlack; }

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1e3);
  return text;
}

/// "a and d", "alpha, d and theta".
std::string joined(const std::vector<const char*>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + std::string(names[i]);
  return text;
}

}  // namespace

TaskVerdict reachVerdict(const Robot& robot, const LessonTask& task, const Eigen::VectorXd& q) {
  const double distance = (forwardKinematics(robot, q).translation() - task.position).norm();
  if (distance <= task.within) return {true, "reached: the tool is " + millimetres(distance) + " from the target"};
  return {false,
          "the tool is " + millimetres(distance) + " from the target (within " + millimetres(task.within) + " counts)"};
}

TaskVerdict numberVerdict(const LessonTask& task, double given) {
  if (std::isfinite(given) && std::abs(given - task.answer) <= task.within) return {true, "right"};
  return {false, "not right yet: try again"};
}

TaskVerdict dhRowVerdict(const Robot& robot, const LessonTask& task, const DhRow& given) {
  // The step's robot may have been edited in the step (another description, fewer joints).
  if (!robot.dh() || task.row < 1 || static_cast<std::size_t>(task.row) > robot.dh()->rows.size())
    return {false, "the robot shown has no D-H row " + std::to_string(task.row) + " of its own now: reset the step"};
  const DhRow& row = robot.dh()->rows[static_cast<std::size_t>(task.row - 1)];
  std::vector<const char*> wrong;
  if (std::abs(given.a - row.a) > kLengthSlack) wrong.push_back("a");
  if (!sameAngle(given.alpha, row.alpha)) wrong.push_back("alpha");
  if (std::abs(given.d - row.d) > kLengthSlack) wrong.push_back("d");
  if (!sameAngle(given.theta, row.theta)) wrong.push_back("theta");
  if (wrong.empty()) return {true, "right: row " + std::to_string(task.row) + " is the robot's"};
  return {false, "not yet: " + joined(wrong) + (wrong.size() == 1 ? " is" : " are") + " not right"};
}

BranchQuestion branchQuestion(const Robot& robot, const LessonTask& task, const Eigen::VectorXd& q) {
  JogTarget target = jogTargetAt(forwardKinematics(robot, q));
  target.position = task.position;
  if (task.tool_angle) target.heading = *task.tool_angle;
  if (task.rpy) target.rpy = *task.rpy;
  const std::optional<IkBranches> ik = closedFormBranches(robot, target);
  BranchQuestion question;
  if (!ik) {
    question.reason = "this robot has no closed-form IK to take a branch of";
    return question;
  }
  for (const IkBranch& branch : ik->branches) question.names.push_back(branch.name);
  question.taken = branchToShow(*ik, 0, false);
  if (!question.taken)
    question.reason = ik->reason.empty() ? "no branch reaches the target within the limits" : ik->reason;
  return question;
}

BranchQuestion branchQuestion(const Robot& robot, const LessonStep& step) {
  const bool own_q = step.q && step.q->size() == static_cast<std::size_t>(robot.dof());  // a robot edited since
  const Eigen::VectorXd q = own_q ? Eigen::Map<const Eigen::VectorXd>(step.q->data(), robot.dof()).eval()
                                  : Eigen::VectorXd::Zero(robot.dof()).eval();
  return branchQuestion(robot, *step.task, q);
}

TaskVerdict branchVerdict(const BranchQuestion& question, int chosen) {
  if (!question.taken) return {false, question.reason};
  const std::string& taken = question.names[static_cast<std::size_t>(*question.taken)];
  if (chosen == *question.taken) return {true, "right: the jog takes " + taken};
  return {false, "not that one: the jog takes " + taken + ", the first branch within the limits"};
}

}  // namespace kinelab
