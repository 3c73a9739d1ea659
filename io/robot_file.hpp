// Robot files (YAML): joints with limits, one kinematic description (dh, ets or screws), base and
// tool, all in the units the file states. See assets/robots/README.md for the format.
#pragma once

#include <string>

#include "robot.hpp"
#include "file_error.hpp"

namespace kinelab {

/// Reads a robot file. Throws FileError naming file, line and key for any problem: syntax, unknown
/// or missing keys, non-numbers, NaN/infinity, reversed limits, improper rotations, zero joints.
Robot loadRobotFile(const std::string& path);

/// Whether a robot file gives a base and a tool (the D-H checker takes a part left out to be the
/// robot's own frame 0 or flange).
struct RobotFileParts {
  bool base = false;
  bool tool = false;
};
/// As loadRobotFile, and which parts the file gives.
Robot loadRobotFile(const std::string& path, RobotFileParts& parts);

/// The same for text already in memory; `file` names it in messages.
Robot parseRobotFile(const std::string& text, const std::string& file);

class Field;
/// A robot file's map wherever it sits: a file's root, or a scene's inline `robot:`. Mesh paths
/// are relative to the file the field is in.
Robot readRobot(const Field& map);

}  // namespace kinelab
