// `kinelab plot`: a scene's CLIK run plotted headless, as PNG (through EGL) or SVG, for handouts.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace kinelab {

/// The options `kinelab plot` takes with a value.
const std::vector<std::string>& plotValuedOptions();

/// kinelab plot SCENE [--series a,b,..] [--size WxH] [--log] [--from T] [--ui-scale S] [--dark]
/// -o plot.png|plot.svg. Throws UsageError for bad options (an unknown series names the ones the
/// run has), std::runtime_error for a robot without a path.
int runPlot(const CommandLine& line, std::ostream& out);
/// The checks of runPlot that need no run: the options and the scene file (for the fuzzer).
void checkPlotCommand(const CommandLine& line);

}  // namespace kinelab
