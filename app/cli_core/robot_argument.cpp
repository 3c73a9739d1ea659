// Reading the ROBOT argument and the URDF options.
#include "robot_argument.hpp"

#include "package_path.hpp"
#include "robot_library.hpp"

namespace kinelab {

std::vector<std::string> withUrdfOptions(std::vector<std::string> options) {
  options.insert(options.end(), kUrdfOptionNames.begin(), kUrdfOptionNames.end());
  return options;
}

UrdfOptions urdfOptions(const CommandLine& line) {
  return {line.textOption("tip"), splitColonList(line.textOption("package-path"))};
}

Robot robotArgument(const CommandLine& line) {
  if (line.positional.empty())
    throw UsageError("'" + line.command + "' needs a ROBOT (a preset name, a robot file or a URDF file)");
  return loadRobot(line.positional[0], urdfOptions(line));
}

}  // namespace kinelab
