// The series palette and fitting a view to a figure's data.
#include "plot_figure.hpp"

#include <array>

namespace kinelab::plot {

Rgba seriesColour(int k) {
  static constexpr std::array<Rgba, 10> kTab10 = {{{31, 119, 180, 255},
                                                   {255, 127, 14, 255},
                                                   {44, 160, 44, 255},
                                                   {214, 39, 40, 255},
                                                   {148, 103, 189, 255},
                                                   {140, 86, 75, 255},
                                                   {227, 119, 194, 255},
                                                   {127, 127, 127, 255},
                                                   {188, 189, 34, 255},
                                                   {23, 190, 207, 255}}};
  return kTab10[static_cast<std::size_t>(((k % 10) + 10) % 10)];
}

bool bandShown(const Figure& figure, const Band& band) {
  if (band.series.empty()) return true;
  for (const Series& s : figure.series)
    if (s.name == band.series) return s.visible;
  return true;
}

View fitView(const Figure& figure, double from) {
  Extent xs(false);
  std::vector<Extent> ys;
  for (const YAxis& axis : figure.axes) ys.emplace_back(axis.log);
  for (const Series& s : figure.series) {
    if (!s.visible || !s.x || !s.y || s.axis < 0 || static_cast<std::size_t>(s.axis) >= ys.size()) continue;
    Extent& y = ys[static_cast<std::size_t>(s.axis)];
    const std::size_t count = std::min(s.x->size(), s.y->size());
    for (std::size_t i = 0; i < count; ++i) {
      if ((*s.x)[i] < from) continue;
      xs.add((*s.x)[i]);
      y.add((*s.y)[i]);
    }
  }
  for (const Band& band : figure.bands)
    if (band.axis >= 0 && static_cast<std::size_t>(band.axis) < ys.size() && bandShown(figure, band)) {
      ys[static_cast<std::size_t>(band.axis)].add(band.lo);
      ys[static_cast<std::size_t>(band.axis)].add(band.hi);
    }
  View view;
  view.x = xs.range(0.0);
  for (const Extent& y : ys) view.y.push_back(y.range(0.05));
  return view;
}

}  // namespace kinelab::plot
