// The ROBOT argument every robot command takes, with the options that say how a URDF is read:
// --tip LINK (where its chain ends) and --package-path DIR[:DIR...] (where package:// meshes are).
#pragma once

#include <string>
#include <vector>

#include "command_line.hpp"
#include "robot.hpp"
#include "urdf_file.hpp"

namespace kinelab {

/// The URDF options' names, for a command's valued and allowed options.
inline const std::vector<std::string> kUrdfOptionNames{"tip", "package-path"};
/// `options` and the URDF options.
std::vector<std::string> withUrdfOptions(std::vector<std::string> options);

UrdfOptions urdfOptions(const CommandLine& line);
/// The robot named by the first positional argument (a UsageError when there is none).
Robot robotArgument(const CommandLine& line);

}  // namespace kinelab
