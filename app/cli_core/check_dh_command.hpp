// `kinelab check-dh`: a student's D-H table (a robot file) checked against the robot it describes,
// or a folder of them graded into a CSV file.
#pragma once

#include <ostream>
#include <string>

#include "command_line.hpp"

namespace kinelab {

/// Exit status 0 when the table is correct (an equivalent one included), 1 when it is wrong; bad
/// input throws (status 2). For a folder: 0 when every file is correct, else 1.
int runCheckDh(const CommandLine& line, std::ostream& out);

/// The help text of check-dh, or null for another command.
const char* checkDhCommandHelp(const std::string& command);

}  // namespace kinelab
