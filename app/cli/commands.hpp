// The command line's subcommands in one place: which options take a value, and running one.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace kinelab {

/// The options of `command` that take a value (every other --x is a flag).
const std::vector<std::string>& valuedOptions(const std::string& command);

/// Runs `line.command` (fk, ik, clik, render, gui, ...; empty: the default job) and returns the
/// exit status; bad input throws (UsageError, FileError, std::runtime_error) for main to print.
int runCommand(const CommandLine& line, std::ostream& out, std::ostream& err);

/// The help text of `command` (`kinelab help COMMAND`, `kinelab COMMAND --help`), each kept in the
/// command's own file beside the options it takes; null for no such command.
const char* commandHelp(const std::string& command);

}  // namespace kinelab
