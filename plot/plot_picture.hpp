// A laid-out plot as drawing primitives in pixels (y down): filled rectangles, polylines and text
// placed by its top-left corner. The app paints it with ImGui's draw list, headless PNGs use the
// same painter, and svg_writer writes it as SVG.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "plot_figure.hpp"

namespace kinelab::plot {

struct Point {
  float x = 0.0f, y = 0.0f;
};

struct Box {
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct FilledBox {
  Box box;
  Rgba colour;
};

struct Polyline {
  std::vector<Point> points;
  Rgba colour;
  float width = 1.0f;
  bool clipped = false;  ///< clipped to the picture's data area
};

struct Text {
  Point top_left;
  std::string text;  ///< UTF-8
  Rgba colour;
};

struct Picture {
  float width = 0.0f, height = 0.0f;
  Rgba background;
  Box data_area;                 ///< where the data is drawn: the mapping for the mouse, and the clip box
  std::vector<FilledBox> boxes;  ///< drawn first
  std::vector<Polyline> lines;
  std::vector<Text> texts;  ///< drawn last
  /// The legend's entries, one per series in the figure's order: a click there toggles the series.
  std::vector<Box> legend_entries;
};

}  // namespace kinelab::plot
