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

/// The same for text already in memory; `file` names it in messages.
Robot parseRobotFile(const std::string& text, const std::string& file);

}  // namespace kinelab
