// A robot as a URDF file: one link per body (base_link, link1 ... linkN, tool), one joint per
// joint with its origin taken from the model at q = 0 and the offset folded in, the visuals
// referenced (meshes by path relative to the file, primitives as URDF's own). Any description
// writes, since the compiled chain carries every joint's frame; reading the file back gives the same
// FK, and Debian's check_urdf accepts it.
#pragma once

#include <string>

#include "robot.hpp"

namespace kinelab {

/// The file's text. Mesh paths are written relative to `folder` (the file's folder).
std::string urdfText(const Robot& robot, const std::string& folder);
/// Writes it to `path` all or nothing; throws std::runtime_error naming the file when it cannot.
void saveUrdfFile(const Robot& robot, const std::string& path);

}  // namespace kinelab
