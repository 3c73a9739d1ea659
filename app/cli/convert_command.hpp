// `kinelab convert`: a robot written in another description, as a robot file (D-H derived by
// common normals, elementary transforms or screws) or as a URDF, with the FK difference measured
// on the file read back.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "description_conversion.hpp"
#include "robot.hpp"

namespace kinelab {

struct ConvertRequest {
  explicit ConvertRequest(Robot robot_) : robot(std::move(robot_)) {}
  Robot robot;
  std::string source;  ///< as the command line names it
  std::string output;
  bool urdf = false;  ///< write URDF (else a robot file in `kind`)
  DescriptionKind kind = DescriptionKind::DenavitHartenberg;
  DhConvention convention = DhConvention::Standard;
  DhSignRule rule = DhSignRule::PositiveA;  ///< a derived table's x directions (--dh-rule)
};
ConvertRequest parseConvertRequest(const CommandLine& line);
int runConvert(const CommandLine& line, std::ostream& out);

/// The help text of convert (`kinelab help COMMAND`), or null for another command.
const char* convertCommandHelp(const std::string& command);

}  // namespace kinelab
