// `kinelab render`: headless screenshots (EGL, no window system) of a scene or robot, image
// sequences over a run, and a frame-time benchmark.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "headless_platform.hpp"
#include "render_options.hpp"
#include "renderer.hpp"
#include "scene_results.hpp"
#include "view_state.hpp"

namespace kinelab {

/// The request's document and view, loaded and applied (checked before anything is computed).
std::pair<std::shared_ptr<const SceneDocument>, ViewState> requestedScene(const RenderRequest& request);
/// `view` with its camera framed on `results` for a picture of width x height px; throws the
/// results' first problem instead (a picture without a part would mislead).
ViewState framedView(const SceneResults& results, ViewState view, int width, int height);
/// One picture of `results` as `view` shows it, at the platform's size.
Image drawFrame(const SceneResults& results, const ViewState& view, HeadlessPlatform& platform, Renderer& renderer);

int runRender(const CommandLine& line, std::ostream& out);

/// `kinelab` with no arguments: the default scene headless into kinelab-seed-inverse.png here.
int runDefaultScreenshot(std::ostream& out);

}  // namespace kinelab
