// How a plot is being looked at: its zoom, the series its legend hid, a box zoom being dragged and
// the size it was last drawn at. Plain data, without ImGui's types, so that the app's state that
// keeps one per tab can be taken by code that knows nothing of widgets.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plot_figure.hpp"
#include "plot_picture.hpp"

namespace kinelab {

struct PlotInteraction {
  std::optional<plot::View> zoom;       ///< none: fitted to the data every frame
  std::set<std::string> hidden;         ///< series names the legend turned off
  std::optional<plot::Point> box_from;  ///< a box zoom being dragged, from here (window px)
  plot::Point size{640.0f, 240.0f};     ///< as last drawn, px: what an export is laid out for
  /// The legend's entries as last drawn, in window pixels (the window test clicks them).
  std::vector<std::pair<std::string, plot::Box>> legend;
  std::string hovered;  ///< the series whose legend entry the mouse was over last frame: its band is filled
};

}  // namespace kinelab
