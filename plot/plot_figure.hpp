// What one plot shows, as plain data: series over a shared x axis (time), one or two y axes with
// their titles and units, shaded bands (joint limits), a cursor, a note and markers of moments. The app's
// tabs, `kinelab plot` and the tests build these; plot_layout turns one into a picture.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "axis_range.hpp"

namespace kinelab::plot {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

/// The colour of series k in a plot (the ten-colour palette of matplotlib's "tab10").
Rgba seriesColour(int k);

struct YAxis {
  std::string quantity;  ///< "position error", "joint position"
  std::string unit;      ///< "m", "deg", "rad/s", or "" for a pure number; small lengths show in mm, µm or nm
  bool log = false;
};

struct Series {
  std::string name;  ///< the legend's entry
  Rgba colour;
  std::shared_ptr<const std::vector<double>> x;  ///< shared by the series of one run
  std::shared_ptr<const std::vector<double>> y;  ///< in the axis's unit, as many as x
  int axis = 0;                                  ///< 0: left, 1: right
  bool visible = true;                           ///< off: greyed in the legend, not drawn
};

/// A shaded horizontal band between two values of an axis (a joint's limits), with lines at its edges.
struct Band {
  double lo = 0.0, hi = 0.0;
  int axis = 0;
  Rgba colour;
  std::string series;  ///< the series it belongs to (a joint's limits): hidden with it; empty: the figure's own
};

/// A moment marked across the data: a vertical line and a short label at its foot ("runaway").
struct Marker {
  double x = 0.0;
  std::string label;
};

struct Figure {
  std::string x_quantity = "time", x_unit = "s";
  std::vector<YAxis> axes;  ///< one or two
  std::vector<Series> series;
  std::vector<Band> bands;
  double cursor = -1.0;  ///< x of the time cursor; negative: none
  /// The series whose band is filled when several bands overlap (the legend entry hovered); the
  /// others are drawn as their edges. Empty: a band is filled only when it is the only one.
  std::string highlighted;
  std::string note;             ///< said in amber inside the plot (a diverged run, say); empty: none
  std::vector<Marker> markers;  ///< in the note's colour
};

/// The visible part of a figure: its x range and one range per y axis.
struct View {
  AxisRange x;
  std::vector<AxisRange> y;
  bool operator==(const View&) const = default;
};

/// False for the band of a hidden series: it is neither drawn nor fitted.
bool bandShown(const Figure& figure, const Band& band);

/// The view that shows every visible series and band from x = `from` on (the whole run by default;
/// "fit after the start-up transient" passes the end of the transient).
View fitView(const Figure& figure, double from = -1e300);

}  // namespace kinelab::plot
