// `kinelab plot`: a scene's CLIK run plotted headless, as PNG (through EGL) or SVG, for handouts.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "plot_still.hpp"

namespace kinelab {

struct PlotRequest {
  std::string subject, output;
  std::vector<std::string> series{"err_norm"};
  PlotStillRequest still;
  bool log = false;
  double from = -1e300;  ///< fit the data from this time on (s)
};

/// The options of `kinelab plot` checked (UsageError naming the one at fault); nothing is loaded.
PlotRequest parsePlotRequest(const CommandLine& line);

/// The options `kinelab plot` takes with a value.
const std::vector<std::string>& plotValuedOptions();

/// kinelab plot SCENE [--series a,b,..] [--size WxH] [--log] [--from T] [--ui-scale S] [--dark]
/// -o plot.png|plot.svg. Throws UsageError for bad options (an unknown series names the ones the
/// run has), std::runtime_error for a robot without a path.
int runPlot(const CommandLine& line, std::ostream& out);

/// The help text of plot (`kinelab help COMMAND`), or null for another command.
const char* plotCommandHelp(const std::string& command);

}  // namespace kinelab
