// Plot layout: margins, ticks, grid, series decimated per pixel column, legend and note.
#include "plot_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>

#include "axis_ticks.hpp"
#include "plot_legend.hpp"

namespace kinelab::plot {
namespace {

struct Tick {
  double value;
  std::string label;
};

struct AxisLayout {
  AxisRange range;  ///< in the unit shown
  ShownUnit unit;
  std::vector<Tick> ticks;
  std::string title;
};

std::string titleOf(const std::string& quantity, const std::string& unit) {
  return unit.empty() ? quantity : quantity + " (" + unit + ")";
}

/// Ticks for `range`: decades on a log axis, else nice steps; at most `max_ticks`.
std::vector<Tick> ticksFor(const AxisRange& range, int max_ticks) {
  std::vector<Tick> ticks;
  if (range.log) {
    for (const int e : decadeTicks(std::log10(range.lo), std::log10(range.hi), max_ticks))
      ticks.push_back({std::pow(10.0, e), decadeLabel(e)});
    return ticks;
  }
  const std::vector<double> values = linearTicks(range.lo, range.hi, max_ticks);
  const double step = values.size() > 1 ? values[1] - values[0] : std::max(range.hi - range.lo, 1e-300);
  for (const double v : values) ticks.push_back({v, tickLabel(v, step)});
  return ticks;
}

AxisLayout yAxisLayout(const YAxis& axis, const AxisRange& range, int max_ticks) {
  AxisLayout layout;
  layout.unit =
      axis.log ? ShownUnit{axis.unit, 1.0} : shownUnit(axis.unit, std::max(std::abs(range.lo), std::abs(range.hi)));
  layout.range = {range.lo * layout.unit.factor, range.hi * layout.unit.factor, range.log};
  layout.ticks = ticksFor(layout.range, max_ticks);
  layout.title = titleOf(axis.quantity, layout.unit.unit);
  return layout;
}

float widestLabel(const AxisLayout& axis, const TextMetrics& metrics) {
  float widest = 0.0f;
  for (const Tick& t : axis.ticks) widest = std::max(widest, metrics.width(t.label));
  return widest;
}

/// The series as polylines in pixels: per pixel column its first, lowest, highest and last points
/// in their order (so a one-step spike still shows); a gap (a non-finite value, or one <= 0 on a
/// log axis) breaks the line.
std::vector<Polyline> seriesLines(const Series& s, const AxisRange& x, const AxisRange& y, double y_factor,
                                  const Box& area, float width) {
  std::vector<Polyline> lines(1, Polyline{{}, s.colour, width, true});
  const std::vector<double>& xs = *s.x;
  const std::vector<double>& ys = *s.y;
  const float w = area.x1 - area.x0, h = area.y1 - area.y0;
  const UnitMapping x_unit(x), y_unit(y);
  auto pixel = [&](std::size_t i) {
    return Point{area.x0 + static_cast<float>(x_unit(xs[i])) * w,
                 area.y1 - static_cast<float>(y_unit(ys[i] * y_factor)) * h};
  };
  constexpr long kNone = std::numeric_limits<long>::min();
  long column = kNone;
  std::size_t first = 0, lowest = 0, highest = 0, last = 0;
  auto closeColumn = [&]() {
    if (column == kNone) return;
    std::size_t previous = first;
    for (const std::size_t i : {std::min(lowest, highest), std::max(lowest, highest), last})
      if (i != previous) lines.back().points.push_back(pixel(previous = i));
    column = kNone;
  };
  const std::size_t count = std::min(xs.size(), ys.size());
  for (std::size_t i = 0; i < count; ++i) {
    const double u = x_unit(xs[i]), v = y_unit(ys[i] * y_factor);
    if (!std::isfinite(u) || !std::isfinite(v)) {
      closeColumn();
      if (!lines.back().points.empty()) lines.push_back(Polyline{{}, s.colour, width, true});
      continue;
    }
    if (i + 1 < count && x_unit(xs[i + 1]) < 0.0) continue;  // left of the view, but for the last point before it
    const long c = std::lround(std::floor(u * static_cast<double>(w)));
    if (c != column) {
      closeColumn();
      column = c;
      first = lowest = highest = i;
      lines.back().points.push_back(pixel(i));
    }
    if (ys[i] < ys[lowest]) lowest = i;
    if (ys[i] > ys[highest]) highest = i;
    last = i;
    if (u > 1.0) break;  // the first point past the right edge keeps the line to it
  }
  closeColumn();
  std::erase_if(lines, [](const Polyline& l) { return l.points.size() < 2; });
  return lines;
}

void addFrameAndGrid(Picture& p, const AxisLayout& x, const AxisLayout& y0, const Theme& theme) {
  const Box& a = p.data_area;
  for (const Tick& t : x.ticks) {
    const float px = a.x0 + static_cast<float>(x.range.toUnit(t.value)) * (a.x1 - a.x0);
    p.lines.push_back({{{px, a.y0}, {px, a.y1}}, theme.grid, 1.0f, false});
  }
  for (const Tick& t : y0.ticks) {
    const float py = a.y1 - static_cast<float>(y0.range.toUnit(t.value)) * (a.y1 - a.y0);
    p.lines.push_back({{{a.x0, py}, {a.x1, py}}, theme.grid, 1.0f, false});
  }
  p.lines.push_back({{{a.x0, a.y0}, {a.x1, a.y0}, {a.x1, a.y1}, {a.x0, a.y1}, {a.x0, a.y0}}, theme.frame, 1.0f, false});
}

void addTickLabels(Picture& p, const AxisLayout& x, const std::vector<AxisLayout>& ys, const TextMetrics& m, float pad,
                   const Theme& theme) {
  const Box& a = p.data_area;
  // A label that would touch the one before it is left out (its grid line stays): a small or
  // large-scaled plot keeps fewer labels instead of printing them over each other.
  float x_free = -1e30f;
  for (const Tick& t : x.ticks) {
    const float px = a.x0 + static_cast<float>(x.range.toUnit(t.value)) * (a.x1 - a.x0);
    const float w = m.width(t.label), left = std::clamp(px - w / 2.0f, 0.0f, p.width - w);
    if (left < x_free) continue;
    p.texts.push_back({{left, a.y1 + pad / 2.0f}, t.label, theme.text});
    x_free = left + w + pad / 2.0f;
  }
  const std::string x_title = titleOf(x.title, x.unit.unit);
  p.texts.push_back(
      {{(a.x0 + a.x1 - m.width(x_title)) / 2.0f, a.y1 + pad / 2.0f + m.line_height}, x_title, theme.text});
  for (std::size_t k = 0; k < ys.size(); ++k) {
    const AxisLayout& y = ys[k];
    float y_free = 1e30f;  // labels go up from the bottom
    for (const Tick& t : y.ticks) {
      const float py = a.y1 - static_cast<float>(y.range.toUnit(t.value)) * (a.y1 - a.y0) - m.line_height / 2.0f;
      if (py + m.line_height > y_free || py < a.y0 - pad / 4.0f) continue;  // under the one below, or on the axis title
      const float px = k == 0 ? a.x0 - pad / 2.0f - m.width(t.label) : a.x1 + pad / 2.0f;
      p.texts.push_back({{px, py}, t.label, theme.text});
      y_free = py;
    }
    // Titles sit above their axis, horizontal (rotated text reads badly on a projector).
    const float tx =
        k == 0 ? std::max(0.0f, a.x0 - widestLabel(y, m) - pad / 2.0f) : std::max(a.x1 - m.width(y.title), 0.0f);
    p.texts.push_back(
        {{k == 0 ? tx : std::min(tx + pad, p.width - m.width(y.title)), a.y0 - m.line_height - pad / 4.0f},
         y.title,
         theme.text});
  }
}

/// The figure's bands (joint limits, obstacle insides): their edges, and a pale fill between them
/// for the only band or the highlighted series' one; a hidden series' band is not drawn.
void addBands(Picture& p, const Figure& figure, const std::vector<AxisLayout>& ys) {
  const float data_height = p.data_area.y1 - p.data_area.y0;
  std::size_t shown = 0;
  for (const Band& band : figure.bands) shown += bandShown(figure, band) ? 1 : 0;
  for (const Band& band : figure.bands) {
    if (!bandShown(figure, band)) continue;
    // Overlapping fills would tint the whole plot: one band is filled, the others are edges.
    const bool filled = shown == 1 || (!band.series.empty() && band.series == figure.highlighted);
    const AxisLayout& y = ys[static_cast<std::size_t>(std::clamp(band.axis, 0, static_cast<int>(ys.size()) - 1))];
    const float y_hi = p.data_area.y1 - static_cast<float>(y.range.toUnit(band.hi * y.unit.factor)) * data_height;
    const float y_lo = p.data_area.y1 - static_cast<float>(y.range.toUnit(band.lo * y.unit.factor)) * data_height;
    if (!std::isfinite(y_hi) || !std::isfinite(y_lo)) continue;
    const float a = std::clamp(y_hi, p.data_area.y0, p.data_area.y1),
                b = std::clamp(y_lo, p.data_area.y0, p.data_area.y1);
    Rgba fill = band.colour;
    fill.a = 28;
    if (filled && b > a) p.boxes.push_back({{p.data_area.x0, a, p.data_area.x1, b}, fill});
    for (const float edge : {y_hi, y_lo})
      if (edge >= p.data_area.y0 && edge <= p.data_area.y1)
        p.lines.push_back({{{p.data_area.x0, edge}, {p.data_area.x1, edge}}, band.colour, 1.0f, false});
  }
}

/// The markers' lines and labels (a label at the foot of its line, right of it, or left of it
/// near the right edge); returns the boxes the lines and labels take, for the legend to keep clear of.
std::vector<Box> addMarkers(Picture& p, const Figure& figure, const AxisRange& x, const TextMetrics& m, float pad,
                            const Theme& theme) {
  std::vector<Box> taken;
  const Box& a = p.data_area;
  for (const Marker& marker : figure.markers) {
    const double u = x.toUnit(marker.x);
    if (!(u >= 0.0 && u <= 1.0)) continue;
    const float px = a.x0 + static_cast<float>(u) * (a.x1 - a.x0), w = m.width(marker.label);
    const float top = figure.note.empty() ? a.y0 : a.y0 + m.line_height + pad / 2.0f;  // under the note's line
    p.lines.push_back({{{px, top}, {px, a.y1}}, theme.note, 2.0f, false});
    const float left = px + pad / 4.0f + w <= a.x1 ? px + pad / 4.0f : px - pad / 4.0f - w;
    Box box{left, a.y1 - m.line_height - pad / 4.0f, left + w, a.y1 - pad / 4.0f};
    // Markers close together (out of reach, then the runaway) stack their labels upwards.
    for (const Box& other : taken)
      if (other.x1 - other.x0 > 2.0f && box.overlaps(other))  // a label, not a line
        box = {box.x0, other.y0 - m.line_height, box.x1, other.y0};
    taken.push_back({px - 1.0f, top, px + 1.0f, a.y1});
    if (box.y0 < top) continue;  // a short plot: the line alone (the note says the time)
    p.texts.push_back({{box.x0, box.y0}, marker.label, theme.note});
    taken.push_back(box);
  }
  return taken;
}

/// Where the legend goes, in the order tried: a corner of the data area that covers no data; one
/// row in the top margin between the axis titles; a column beside the data area or a row under
/// it (the data keeping half the picture's width and height); else the top right corner, over
/// whatever is there (a plot too small for anything else).
enum class LegendPlace { FreeCorner, AboveData, BesideData, UnderData, TopRight };

/// The note's top left corner: inside the data area's top left.
Point notePosition(const Box& data_area, float pad) { return {data_area.x0 + pad / 2.0f, data_area.y0 + pad / 4.0f}; }

/// A row of `width` in the top margin, as far right as the texts there (the axis titles) allow.
std::optional<Box> topMarginRow(const Picture& p, float width, float height, const TextMetrics& m, float pad) {
  std::vector<Box> titles;
  for (const Text& t : p.texts)
    if (t.top_left.y < p.data_area.y0) titles.push_back({t.top_left.x, 0, t.top_left.x + m.width(t.text), 0});
  std::sort(titles.begin(), titles.end(), [](const Box& a, const Box& b) { return a.x0 > b.x0; });
  float right = p.data_area.x1 - pad / 2.0f;
  for (const Box& title : titles)
    if (title.x0 < right && title.x1 + pad > right - width) right = std::min(right, title.x0 - pad);
  if (right - width < pad / 2.0f) return std::nullopt;
  for (const Box& title : titles)
    if (title.x0 < right && title.x1 + pad > right - width) return std::nullopt;
  return Box{right - width, pad / 2.0f, right, pad / 2.0f + height};
}

/// The legend's box at `place`; none when that place has no room.
std::optional<Box> legendBox(const Picture& p, std::span<const Polyline> data, const Figure& figure,
                             const LegendShape& legend, LegendPlace place, const TextMetrics& metrics, float pad,
                             std::vector<Box> keep_clear) {
  const Box& a = p.data_area;
  switch (place) {
    case LegendPlace::FreeCorner: {
      if (!figure.note.empty()) {
        const Point note = notePosition(a, pad);
        keep_clear.push_back({note.x, note.y, note.x + metrics.width(figure.note), note.y + metrics.line_height});
      }
      return freeLegendSpot(a, data, legend, keep_clear, pad);
    }
    case LegendPlace::AboveData: return topMarginRow(p, legend.width, legend.height, metrics, pad);
    case LegendPlace::BesideData:
      return Box{p.width - pad / 2.0f - legend.width, a.y0, p.width - pad / 2.0f, a.y0 + legend.height};
    case LegendPlace::UnderData: {
      if (legend.width > a.x1 - a.x0) return std::nullopt;
      const float y0 = p.height - pad / 4.0f - legend.height;
      return Box{std::max(a.x0, a.x1 - legend.width), y0, a.x1, y0 + legend.height};
    }
    case LegendPlace::TopRight: break;
  }
  const float y0 = a.y0 + (legend.column ? pad / 2.0f : pad / 8.0f);
  return Box{std::max(a.x0, a.x1 - pad / 2.0f - legend.width), y0, a.x1 - pad / 2.0f, y0 + legend.height};
}

/// The margins round the data area: room for the tick labels and titles, and for the legend
/// beside or under the data when it goes there.
struct Margins {
  float left, top, right, bottom;
};

/// The legend's shape at `place`: a row above or under the data, a column beside it, else
/// whichever fits the data area's height.
LegendShape legendShapeAt(LegendPlace place, const Figure& figure, const TextMetrics& m, float pad, float data_height) {
  if (place == LegendPlace::AboveData || place == LegendPlace::UnderData) return legendRow(figure, m, pad);
  const LegendShape shape = legendShape(figure, m, pad, data_height);
  return place == LegendPlace::BesideData && !shape.column ? LegendShape{} : shape;
}

float padFor(const TextMetrics& metrics) { return std::round(0.6f * metrics.line_height); }

/// A plot drawn up to its legend and note.
struct Drawing {
  Picture picture;
  std::size_t first_data_line = 0, data_lines = 0;  ///< the series' lines in picture.lines
  std::vector<Box> markers;                         ///< what the markers take, for the legend to keep clear of
  float legend_room = 0.0f;  ///< px: the data area's height before any room for the legend, for its shape
};

/// The plot without its legend, its margins widened for a legend beside or under the data when
/// `place` says so; none when that leaves the data less than half the picture's width or height.
std::optional<Drawing> draw(const Figure& figure, const View& view, float width, float height,
                            const TextMetrics& metrics, const Theme& theme, LegendPlace place) {
  Drawing d;
  Picture& p = d.picture;
  p.width = width;
  p.height = height;
  p.background = theme.background;
  const float line = metrics.line_height, pad = padFor(metrics);
  Margins margin{0.0f, pad / 2.0f + line + pad / 2.0f, 0.0f, pad / 2.0f + 2.0f * line + pad / 2.0f};
  d.legend_room = height - margin.top - margin.bottom;
  const LegendShape legend = legendShapeAt(place, figure, metrics, pad, d.legend_room);
  if (place == LegendPlace::BesideData && legend.width <= 0.0f) return std::nullopt;  // no column fits beside
  if (place == LegendPlace::UnderData) margin.bottom += legend.height + pad / 4.0f;
  // A tick label every 1.5 lines at most: dense enough to read values off, never touching.
  const int y_ticks = std::max(2, static_cast<int>((height - margin.top - margin.bottom) / (1.5f * line)));
  std::vector<AxisLayout> ys;
  for (std::size_t k = 0; k < figure.axes.size(); ++k) ys.push_back(yAxisLayout(figure.axes[k], view.y[k], y_ticks));
  margin.left = pad + std::max(widestLabel(ys[0], metrics), 2.0f * line) + pad / 2.0f;
  margin.right = ys.size() > 1 ? pad / 2.0f + std::max(widestLabel(ys[1], metrics), 2.0f * line) + pad : pad;
  if (place == LegendPlace::BesideData) margin.right += legend.width + pad / 2.0f;
  const bool squeezed =
      width - margin.left - margin.right < width / 2.0f || height - margin.top - margin.bottom < height / 2.0f;
  if (squeezed && (place == LegendPlace::BesideData || place == LegendPlace::UnderData)) return std::nullopt;
  p.data_area = {margin.left, margin.top, std::max(margin.left + 1.0f, width - margin.right),
                 std::max(margin.top + 1.0f, height - margin.bottom)};
  AxisLayout x;
  x.range = view.x;
  x.title = figure.x_quantity;
  x.unit = {figure.x_unit, 1.0};
  const float data_width = p.data_area.x1 - p.data_area.x0;
  x.ticks = ticksFor(x.range, std::max(2, static_cast<int>(data_width / (5.0f * line))));

  p.boxes.push_back({{0, 0, width, height}, theme.background});
  p.boxes.push_back({p.data_area, theme.data_background});
  addBands(p, figure, ys);
  addFrameAndGrid(p, x, ys[0], theme);
  d.first_data_line = p.lines.size();
  for (const Series& s : figure.series) {
    if (!s.visible || !s.x || !s.y) continue;
    const AxisLayout& y = ys[static_cast<std::size_t>(std::clamp(s.axis, 0, static_cast<int>(ys.size()) - 1))];
    for (Polyline& l : seriesLines(s, view.x, y.range, y.unit.factor, p.data_area, 1.5f))
      p.lines.push_back(std::move(l));
  }
  d.data_lines = p.lines.size() - d.first_data_line;
  if (figure.cursor >= 0.0) {
    const double u = view.x.toUnit(figure.cursor);
    if (u >= 0.0 && u <= 1.0) {
      const float px = p.data_area.x0 + static_cast<float>(u) * data_width;
      p.lines.push_back({{{px, p.data_area.y0}, {px, p.data_area.y1}}, theme.cursor, 1.0f, false});
    }
  }
  addTickLabels(p, x, ys, metrics, pad, theme);
  d.markers = addMarkers(p, figure, x.range, metrics, pad, theme);
  return d;
}

/// The legend's shape and box at `place` in drawing `d`; none when that place has no room.
std::optional<std::pair<LegendShape, Box>> legendSpot(const Drawing& d, const Figure& figure, LegendPlace place,
                                                      const TextMetrics& metrics) {
  const float pad = padFor(metrics);
  const LegendShape legend = legendShapeAt(place, figure, metrics, pad, d.legend_room);
  if (legend.width <= 0.0f && !figure.series.empty()) return std::nullopt;  // a column beside would not fit
  const std::span<const Polyline> data =
      std::span<const Polyline>(d.picture.lines).subspan(d.first_data_line, d.data_lines);
  const std::optional<Box> box = legendBox(d.picture, data, figure, legend, place, metrics, pad, d.markers);
  if (!box) return std::nullopt;
  return std::pair{legend, *box};
}

/// The drawing with its legend at `spot` and the note: the finished picture.
Picture finish(Drawing&& d, const Figure& figure, const std::pair<LegendShape, Box>& spot, const TextMetrics& metrics,
               const Theme& theme) {
  Picture& p = d.picture;
  const float pad = padFor(metrics);
  addLegend(p, figure, spot.first, spot.second, metrics, pad, theme);
  if (!figure.note.empty()) p.texts.push_back({notePosition(p.data_area, pad), figure.note, theme.note});
  return std::move(p);
}

}  // namespace

Theme Theme::light() {
  return {{255, 255, 255, 255}, {255, 255, 255, 255}, {120, 120, 120, 255}, {225, 225, 225, 255}, {40, 40, 40, 255},
          {165, 165, 165, 255}, {0, 0, 0, 170},       {190, 110, 0, 255},   {255, 255, 255, 215}};
}

Theme Theme::dark() {
  return {{36, 36, 40, 255},    {24, 24, 28, 255},    {140, 140, 150, 255}, {58, 58, 66, 255}, {225, 225, 230, 255},
          {110, 110, 118, 255}, {255, 255, 255, 170}, {255, 180, 60, 255},  {36, 36, 40, 215}};
}

Picture layoutPlot(const Figure& figure, const View& view, float width, float height, const TextMetrics& metrics,
                   const Theme& theme) {
  if (figure.axes.empty() || figure.axes.size() > 2)
    throw std::invalid_argument("a plot has one or two y axes, not " + std::to_string(figure.axes.size()));
  if (view.y.size() != figure.axes.size())
    throw std::invalid_argument("the plot's view has " + std::to_string(view.y.size()) + " y ranges for " +
                                std::to_string(figure.axes.size()) + " axes");
  // The places inside the data area and above it share one drawing; only beside and under it
  // need another (the plot is laid out on every frame of the app: at most three drawings).
  Drawing plain = *draw(figure, view, width, height, metrics, theme, LegendPlace::FreeCorner);
  for (const LegendPlace place : {LegendPlace::FreeCorner, LegendPlace::AboveData})
    if (const auto spot = legendSpot(plain, figure, place, metrics))
      return finish(std::move(plain), figure, *spot, metrics, theme);
  for (const LegendPlace place : {LegendPlace::BesideData, LegendPlace::UnderData})
    if (std::optional<Drawing> roomy = draw(figure, view, width, height, metrics, theme, place))
      if (const auto spot = legendSpot(*roomy, figure, place, metrics))
        return finish(std::move(*roomy), figure, *spot, metrics, theme);
  const auto top_right = legendSpot(plain, figure, LegendPlace::TopRight, metrics);
  return finish(std::move(plain), figure, *top_right, metrics, theme);
}

}  // namespace kinelab::plot
