// A plot in an ImGui window: the plot module's picture painted with the draw list, and the mouse
// on it — click or drag to set the time, wheel to zoom time (Shift: the y axes), right drag to
// pan, Ctrl+drag a box to zoom into, double-click to fit, a click on a legend entry to hide or
// show its series. The zoom and the hidden series are plain state the app keeps per plot.
#pragma once

#include <imgui.h>

#include <optional>

#include "plot_interaction.hpp"
#include "plot_layout.hpp"
#include "plot_svg.hpp"  // plotTheme

namespace kinelab {

/// The panels' font as plot text metrics.
plot::TextMetrics imguiTextMetrics();

/// Paints `picture` with its top-left corner at `origin`.
void paintPlot(ImDrawList& draw, const plot::Picture& picture, ImVec2 origin);

/// Draws `figure` (its hidden series off, seen through the zoom) in a `size` box and handles the
/// mouse. Returns the time the user clicked or dragged to, if any.
std::optional<double> plotWidget(const char* id, const plot::Figure& figure, PlotInteraction& interaction, ImVec2 size,
                                 bool light);

/// `figure` with the series the legend turned off marked not visible.
plot::Figure withHiddenSeries(plot::Figure figure, const PlotInteraction& interaction);

/// The view `interaction` shows `figure` through (its zoom, or the fit of its visible series).
plot::View shownView(const plot::Figure& figure, const PlotInteraction& interaction);

}  // namespace kinelab
