// A plot alone, headless, for handouts: the app's painter through EGL into an Image, or the same
// layout as SVG with the text measured in the same font. `kinelab plot` writes either.
#pragma once

#include <string>

#include "image.hpp"
#include "plot_figure.hpp"

namespace kinelab {

struct PlotStillRequest {
  int width = 1280, height = 480;  ///< px
  float ui_scale = 1.0f;           ///< the text size, as in the app
  bool light = true;
};

/// The picture the app's plot pane would show of `figure` through `view`, rendered headless.
/// Throws EglError when there is no EGL device.
Image renderPlotPng(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

/// The same picture drawn offscreen in the current GL context with the current ImGui context's
/// font (the app's, at its UI scale; the font texture must be uploaded): the app's plot export,
/// which no tooltip, window or cursor of the frame can get into.
Image drawPlotOffscreen(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

/// The same plot as an SVG document; no GL (text measured from the font file with the glyph atlas).
std::string plotSvg(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

}  // namespace kinelab
