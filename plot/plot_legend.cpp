// Legend shape, a free spot for it and its entries.
#include "plot_legend.hpp"

#include <algorithm>

namespace kinelab::plot {
namespace {

float swatchLength(const TextMetrics& m) { return 1.5f * m.line_height; }
float rowHeight(const TextMetrics& m, float pad) { return m.line_height + pad / 4.0f; }
float entryWidth(const Series& s, const TextMetrics& m, float pad) {
  return pad / 2.0f + swatchLength(m) + pad / 2.0f + m.width(s.name) + pad / 2.0f;
}

/// True when the segment from p to q meets `box` (Liang-Barsky clipping of the segment to it).
bool segmentMeets(Point p, Point q, const Box& box) {
  double lo = 0.0, hi = 1.0;
  const double d[2] = {q.x - p.x, q.y - p.y};
  const double start[2] = {p.x, p.y}, low[2] = {box.x0, box.y0}, high[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (start[k] < low[k] || start[k] > high[k]) return false;
      continue;
    }
    double a = (low[k] - start[k]) / d[k], b = (high[k] - start[k]) / d[k];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    if (lo > hi) return false;
  }
  return true;
}

bool coversData(std::span<const Polyline> data, const Box& box) {
  for (const Polyline& line : data) {
    const std::vector<Point>& points = line.points;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      if (segmentMeets(points[i], points[i + 1], box)) return true;
    if (points.size() == 1 && box.contains(points[0].x, points[0].y)) return true;
  }
  return false;
}

/// One legend entry at (x, y): a swatch in the series' colour (thin and grey when hidden), its name.
void addEntry(Picture& p, const Series& s, float x, float y, float entry_width, const TextMetrics& m, float pad,
              const Theme& theme) {
  const float mid = y + m.line_height / 2.0f;
  const Rgba colour = s.visible ? s.colour : theme.muted;
  p.lines.push_back(
      {{{x + pad / 2.0f, mid}, {x + pad / 2.0f + swatchLength(m), mid}}, colour, s.visible ? 3.0f : 1.0f, false});
  p.texts.push_back({{x + pad + swatchLength(m), y}, s.name, s.visible ? theme.text : theme.muted});
  p.legend_entries.push_back({x, y, x + entry_width, y + rowHeight(m, pad)});
}

}  // namespace

LegendShape legendShape(const Figure& f, const TextMetrics& m, float pad, float data_height) {
  if (f.series.empty()) return {true, 0.0f, 0.0f};
  const float column_height = rowHeight(m, pad) * static_cast<float>(f.series.size()) + pad / 4.0f;
  if (column_height > data_height - pad) return legendRow(f, m, pad);
  float widest = 0.0f;
  for (const Series& s : f.series) widest = std::max(widest, entryWidth(s, m, pad));
  return {true, widest, column_height};
}

LegendShape legendRow(const Figure& f, const TextMetrics& m, float pad) {
  float total = 0.0f;
  for (const Series& s : f.series) total += entryWidth(s, m, pad);
  return {false, total, f.series.empty() ? 0.0f : rowHeight(m, pad)};
}

std::optional<Box> freeLegendSpot(const Box& a, std::span<const Polyline> data, const LegendShape& shape,
                                  const std::vector<Box>& keep_clear, float pad) {
  const float inset = pad / 2.0f;
  const float left = a.x0 + inset, right = a.x1 - inset - shape.width;
  const float top = a.y0 + (shape.column ? inset : pad / 8.0f), bottom = a.y1 - inset - shape.height;
  if (right < left || bottom < top) return std::nullopt;
  for (const Point corner : {Point{right, top}, Point{left, top}, Point{right, bottom}, Point{left, bottom}}) {
    const Box box{corner.x, corner.y, corner.x + shape.width, corner.y + shape.height};
    const bool clear =
        std::none_of(keep_clear.begin(), keep_clear.end(), [&](const Box& other) { return box.overlaps(other); });
    if (clear && !coversData(data, box)) return box;
  }
  return std::nullopt;
}

void addLegend(Picture& p, const Figure& f, const LegendShape& shape, const Box& where, const TextMetrics& m, float pad,
               const Theme& theme) {
  if (f.series.empty()) return;
  p.boxes.push_back({where, theme.legend_background});
  float x = where.x0, y = where.y0 + pad / 8.0f;
  for (const Series& s : f.series) {
    const float width = shape.column ? shape.width : entryWidth(s, m, pad);
    addEntry(p, s, x, y, width, m, pad, theme);
    if (shape.column)
      y += rowHeight(m, pad);
    else
      x += width;
  }
}

}  // namespace kinelab::plot
