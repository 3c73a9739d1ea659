// A robot as a robot file (YAML, the format of assets/robots/README.md): what the app's "save"
// writes after the D-H table was edited. Degrees and metres, each the shortest decimal that
// reads back exactly, so reading the file back gives the same robot.
#pragma once

#include <string>
#include <vector>

#include "robot.hpp"

namespace kinelab {

/// The comment a saved robot file starts with unless the caller gives its own.
inline const std::vector<std::string> kEditedRobotComment{"Written by Kinelab from the robot as edited."};

/// The file's text, in the robot's primary description (dh, ets or screws), after `comments` (one
/// comment line each). Mesh paths are written relative to `folder` (the file's folder).
std::string robotFileText(const Robot& robot, const std::string& folder,
                          const std::vector<std::string>& comments = kEditedRobotComment);
/// Writes it to `path`; throws std::runtime_error naming the file when it cannot.
void saveRobotFile(const Robot& robot, const std::string& path,
                   const std::vector<std::string>& comments = kEditedRobotComment);

}  // namespace kinelab
