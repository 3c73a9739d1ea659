// `kinelab render`: headless screenshots (EGL, no window system) of a scene or robot, image
// sequences over a run, and a frame-time benchmark.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "headless_platform.hpp"
#include "render_options.hpp"
#include "renderer.hpp"

namespace kinelab {

/// One picture of the request at its time, drawn with an existing context and renderer.
Image renderStill(const RenderRequest& request, HeadlessPlatform& platform, Renderer& renderer);

int runRender(const CommandLine& line, std::ostream& out);

/// `kinelab` with no arguments: the default scene headless into kinelab-seed-inverse.png here.
int runDefaultScreenshot(std::ostream& out);

}  // namespace kinelab
