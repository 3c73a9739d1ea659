// Robot files (YAML): joints with limits, one kinematic description (dh, ets or screws), base and
// tool, all in the units the file states. See assets/robots/README.md for the format.
#pragma once

#include <string>

#include "dh_check.hpp"
#include "robot.hpp"
#include "file_error.hpp"

namespace kinelab {

/// Reads a robot file. Throws FileError naming file, line and key for any problem: syntax, unknown
/// or missing keys, non-numbers, NaN/infinity, reversed limits, improper rotations, zero joints.
Robot loadRobotFile(const std::string& path);

/// A robot file read as a student's D-H table, with whether it gives a base and a tool (the
/// checker takes a part left out to be the robot's own frame 0 or flange). Throws as
/// loadRobotFile, and std::invalid_argument naming the file when it has no D-H table.
StudentTable loadStudentTable(const std::string& path);

/// The same for text already in memory; `file` names it in messages.
Robot parseRobotFile(const std::string& text, const std::string& file);

class Field;
/// A robot file's map wherever it sits: a file's root, or a scene's inline `robot:`. Mesh paths
/// are relative to the file the field is in.
Robot readRobot(const Field& map);

}  // namespace kinelab
