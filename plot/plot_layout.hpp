// Lays a Figure out in a box of pixels: margins sized to the tick labels, nice ticks and a grid,
// axis titles with units, bands, series (at most two points per pixel column, the column's lowest
// and highest, so a one-step spike still shows), the cursor, the legend and the note.
#pragma once

#include <functional>

#include "plot_picture.hpp"

namespace kinelab::plot {

/// How wide a text is drawn, px, and the height of a line: the painter's font (ImGui's in the app).
struct TextMetrics {
  std::function<float(const std::string&)> width;
  float line_height = 16.0f;
};

struct Theme {
  Rgba background, data_background, frame, grid, text, muted, cursor, note, legend_background;
  static Theme light();
  static Theme dark();
};

/// The picture of `figure` seen through `view` (one y range per axis of the figure) in a box
/// `width` x `height` px. Throws std::invalid_argument when the view has the wrong number of y
/// ranges, or the figure no axis or more than two.
Picture layoutPlot(const Figure& figure, const View& view, float width, float height, const TextMetrics& metrics,
                   const Theme& theme);

}  // namespace kinelab::plot
