// `kinelab render`: headless screenshots (EGL, no window system) of a scene or robot, image
// sequences over a run, and a frame-time benchmark.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "render_options.hpp"

namespace kinelab {

int runRender(const CommandLine& line, std::ostream& out);

/// `kinelab` with no arguments: the default scene headless into kinelab-seed-inverse.png here.
int runDefaultScreenshot(std::ostream& out);

}  // namespace kinelab
