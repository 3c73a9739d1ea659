// The legend of a plot: its shape (a column, or one row when a column would not fit the plot's
// height), a spot for it inside the data area that covers no data, and its entries. plot_layout
// places it outside the data area when no spot inside is free.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "plot_layout.hpp"

namespace kinelab::plot {

struct LegendShape {
  bool column = true;
  float width = 0.0f, height = 0.0f;  ///< px
};

/// The legend of `figure` for a data area `data_height` px high: a column when it fits, else a
/// row (none without series: width 0).
LegendShape legendShape(const Figure& figure, const TextMetrics& metrics, float pad, float data_height);
/// The legend of `figure` as one row.
LegendShape legendRow(const Figure& figure, const TextMetrics& metrics, float pad);

/// The first of the data area's corners (top right, top left, bottom right, bottom left) where a
/// legend of `shape` crosses none of `data` (the series' lines) and none of `keep_clear` (the
/// note); none when every corner covers something.
std::optional<Box> freeLegendSpot(const Box& data_area, std::span<const Polyline> data, const LegendShape& shape,
                                  const std::vector<Box>& keep_clear, float pad);

/// Draws the legend in `where`: a background box, and per series a swatch, its name and a hit box
/// (Picture::legend_entries).
void addLegend(Picture& picture, const Figure& figure, const LegendShape& shape, const Box& where,
               const TextMetrics& metrics, float pad, const Theme& theme);

}  // namespace kinelab::plot
