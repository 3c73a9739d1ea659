// `kinelab gui`: its options parsed and checked, then the window opened.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "gui.hpp"

namespace kinelab {

/// kinelab gui [SCENE|ROBOT] [--frames N] [--state FILE] [--screenshot FILE] [--ui-scale S], checked.
GuiRequest parseGuiRequest(const CommandLine& line);
/// Opens the window for `kinelab gui ...`. Returns the exit status.
int runGuiCommand(const CommandLine& line, std::ostream& out);

}  // namespace kinelab
