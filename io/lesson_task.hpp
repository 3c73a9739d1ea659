// A lesson step's task for the students, checked by the app: reach a position with the tool, give
// a number, write a row of the robot's D-H table, or predict which IK branch the Cartesian jog
// takes to a target (`task:` in a lesson file; the format is assets/lessons/README.md).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "name_table.hpp"

namespace kinelab {

enum class TaskKind { Reach, Number, DhRow, Branch };
inline constexpr NameTable<TaskKind, 4> kTaskKindNames{{{{TaskKind::Reach, "reach"},
                                                         {TaskKind::Number, "number"},
                                                         {TaskKind::DhRow, "dh_row"},
                                                         {TaskKind::Branch, "branch"}}}};

struct LessonTask {
  TaskKind kind = TaskKind::Reach;
  std::string prompt;  ///< what the students are asked, one line
  /// reach: the tool's position to reach; branch: the jog target's (m, base frame).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// branch: the target's tool angle (a SCARA's, rad) or roll-pitch-yaw (others, rad); none: the
  /// tool as the step's configuration holds it.
  std::optional<double> tool_angle;
  std::optional<Eigen::Vector3d> rpy;
  double answer = 0.0;                            ///< number: the right value
  double within = 0.0;                            ///< reach: m; number: in the answer's own unit
  int row = 1;                                    ///< dh_row: 1..n of the robot's own table
  static constexpr double kDefaultReach = 0.005;  ///< m: a tool placed by hand with the jog's sliders
};

class Field;
struct Units;
class Robot;
/// `task:` of a step whose robot is `robot`, positions and angles in the lesson's units. Throws
/// FileError naming the key: not exactly one kind, an empty prompt, a tolerance out of range, a
/// dh_row of a robot without a D-H table of its own or past its rows, a tool angle and rpy both.
LessonTask readLessonTask(const Field& field, const Robot& robot, const Units& units);

}  // namespace kinelab
