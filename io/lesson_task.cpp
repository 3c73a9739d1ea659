// Reading a step's task: one kind's key, the prompt, and what the kind needs.
#include "lesson_task.hpp"

#include <cmath>

#include "robot.hpp"
#include "yaml_fields.hpp"

namespace kinelab {
namespace {

/// The one kind key the task has.
TaskKind kindOf(const Field& field) {
  std::optional<TaskKind> kind;
  for (const auto& [k, name] : kTaskKindNames.entries) {
    if (!field.has(name)) continue;
    if (kind) field.child(name).fail("a task is one of reach, number, dh_row or branch, not two");
    kind = k;
  }
  if (!kind) field.fail("a task needs one of reach, number, dh_row or branch");
  return *kind;
}

void readBranchTarget(const Field& field, const Units& units, LessonTask& task) {
  task.position = readPoint(field.child("branch"), units.length);
  if (field.has("tool_angle") && field.has("rpy"))
    field.child("rpy").fail("a target gives a tool angle (a SCARA's) or roll-pitch-yaw, not both");
  if (field.has("tool_angle")) task.tool_angle = field.child("tool_angle").number(ranges::kAngle, units.angle);
  if (field.has("rpy")) {
    const std::vector<double> v = field.child("rpy").numbers(3, ranges::kAngle, units.angle);
    task.rpy = Eigen::Vector3d(v[0], v[1], v[2]);
  }
}

}  // namespace

LessonTask readLessonTask(const Field& field, const Robot& robot, const Units& units) {
  field.expectMap({"reach", "number", "dh_row", "branch", "prompt", "within", "tool_angle", "rpy"});
  LessonTask task;
  task.kind = kindOf(field);
  task.prompt = field.child("prompt").text();
  if (task.prompt.empty() || task.prompt.find('\n') != std::string::npos)
    field.child("prompt").fail("a task's prompt is one line of text");
  if (task.kind != TaskKind::Branch)
    for (const char* key : {"tool_angle", "rpy"})
      if (field.has(key)) field.child(key).fail("a tool angle or rpy belongs to a branch task's target");
  if (field.has("within") && (task.kind == TaskKind::DhRow || task.kind == TaskKind::Branch))
    field.child("within").fail("a D-H row is checked as a student's table is, and a branch is right or not");
  switch (task.kind) {
    case TaskKind::Reach:
      task.position = readPoint(field.child("reach"), units.length);
      task.within = field.has("within") ? field.child("within").number(ranges::kTaskTolerance, units.length)
                                        : LessonTask::kDefaultReach;
      break;
    case TaskKind::Number:
      task.answer = field.child("number").number();
      task.within = field.child("within").number(ranges::kTaskTolerance);  // the answer's own unit: no scale
      break;
    case TaskKind::DhRow: {
      if (!robot.dh()) field.child("dh_row").fail("the robot has no D-H table of its own to write a row of");
      const double row = field.child("dh_row").number();
      if (row != std::floor(row) || row < 1 || row > robot.dof())
        field.child("dh_row").fail("a row of this robot's table is a whole number from 1 to " +
                                   std::to_string(robot.dof()));
      task.row = static_cast<int>(row);
      break;
    }
    case TaskKind::Branch: readBranchTarget(field, units, task); break;
  }
  return task;
}

}  // namespace kinelab
