// `kinelab gui`: its options parsed and checked, then the window opened.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "gui.hpp"

namespace kinelab {

/// The options of `gui` that take a value.
const std::vector<std::string>& guiValuedOptions();
/// kinelab gui [SCENE|ROBOT] [--frames N] [--state FILE] [--screenshot FILE] [--places FILE]
/// [--ui-scale S], checked.
GuiRequest parseGuiRequest(const CommandLine& line);
/// Opens the window for `kinelab gui ...`. Returns the exit status.
int runGuiCommand(const CommandLine& line, std::ostream& out);

/// The help text of gui (`kinelab help COMMAND`), or null for another command.
const char* guiCommandHelp(const std::string& command);

}  // namespace kinelab
