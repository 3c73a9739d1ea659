// A plot alone, headless, for handouts: the app's painter through EGL into an Image (the SVG of
// the same layout is plot_svg.hpp's). `kinelab plot` writes either.
#pragma once

#include "image.hpp"
#include "plot_figure.hpp"
#include "plot_svg.hpp"

namespace kinelab {

/// The picture the app's plot pane would show of `figure` through `view`, rendered headless.
/// Throws EglError when there is no EGL device.
Image renderPlotPng(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

/// The same picture drawn offscreen in the current GL context with the current ImGui context's
/// font (the app's, at its UI scale; the font texture must be uploaded): the app's plot export,
/// which no tooltip, window or cursor of the frame can get into.
Image drawPlotOffscreen(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request);

}  // namespace kinelab
