// The commands without GL or video (fk, ik, jacobian, presets, demo, clik, scenes, workspace),
// dispatched by name: the native command line runs them, and so does the page's self-check, so
// the two builds can be compared on the same words.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace kinelab {

/// The options of these commands that take a value (every other --x is a flag).
const std::vector<std::string>& coreValuedOptions();

/// Runs `line.command` when it is one of these and returns its exit status; none for any other
/// command. Bad input throws as runCommand does.
std::optional<int> runCoreCommand(const CommandLine& line, std::ostream& out, std::ostream& err);

/// runCoreCommand on the words of `text` (split at white space, as a shell without quotes would):
/// "fk seed-scara 0.3 -0.8 0.12 0.5 --json". Throws UsageError for any other command.
int runCoreCommandText(const std::string& text, std::ostream& out, std::ostream& err);

}  // namespace kinelab
