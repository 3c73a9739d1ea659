// A plot as SVG, laid out as the app's plot pane lays it out, with its text measured from the
// panels' font file: no GL, no ImGui (`kinelab plot -o .svg` and the Python module's Scene.plot).
#pragma once

#include <string>

#include "plot_figure.hpp"
#include "plot_layout.hpp"

namespace kinelab {

/// A plot picture's size and look, as the app's plot pane would have them.
struct PlotStillRequest {
  int width = 1280, height = 480;  ///< px
  float ui_scale = 1.0f;           ///< the text size, as in the app
  bool light = true;
};

/// The plot's colours in the app's light or dark theme.
plot::Theme plotTheme(bool light);

/// The plot of `figure` through `view` as an SVG document.
std::string plotSvg(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

}  // namespace kinelab
