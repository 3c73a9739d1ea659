// A lesson step's task checked: how far the tool is from the position to reach, whether a number
// or a D-H row is right (naming what is wrong, never the answer), and which IK branch the
// Cartesian jog takes to a target, among the branches the students choose from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dh_table.hpp"
#include "lesson_file.hpp"
#include "lesson_task.hpp"
#include "robot.hpp"

namespace kinelab {

struct TaskVerdict {
  bool right = false;
  std::string text;  ///< "reached: 3.1 mm from the target", "not yet: alpha and theta are not right"
};

/// The tool at `q` against the position to reach: the distance, and whether it is within.
TaskVerdict reachVerdict(const Robot& robot, const LessonTask& task, const Eigen::VectorXd& q);
TaskVerdict numberVerdict(const LessonTask& task, double given);
/// `given` (SI) against the robot's own row: a and d within a millimetre, alpha and theta within
/// half a degree (a turn apart is the same angle); what is wrong named by parameter only. A robot
/// edited to have no such row of its own says so.
TaskVerdict dhRowVerdict(const Robot& robot, const LessonTask& task, const DhRow& given);

/// A branch task's question: the branches' names and the one the jog takes (the first within the
/// limits, as the Cartesian jog picks), or why there is none. The target's tool angle or
/// roll-pitch-yaw is the task's, else the tool's at `q`.
struct BranchQuestion {
  std::vector<std::string> names;
  std::optional<int> taken;
  std::string reason;  ///< why no branch is taken; empty when one is
};
BranchQuestion branchQuestion(const Robot& robot, const LessonTask& task, const Eigen::VectorXd& q);
/// A step's branch task asked from the step's own configuration, whatever has been jogged since:
/// its q, else the arm at q = 0 (a scene's moment: only the tool's orientation comes from it, and
/// a target without one turns the tool as the step's q does; see readLessonTask).
BranchQuestion branchQuestion(const Robot& robot, const LessonStep& step);
/// Right or not, and (the prediction made) the branch the jog takes.
TaskVerdict branchVerdict(const BranchQuestion& question, int chosen);

}  // namespace kinelab
