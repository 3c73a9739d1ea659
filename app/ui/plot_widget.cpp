// Painting plot pictures with ImGui's draw list, and the mouse on a plot.
#include "plot_widget.hpp"

#include <imgui_internal.h>  // SetItemUsingMouseWheel: the wheel zooms the plot, not the panel

#include <algorithm>
#include <cmath>

namespace kinelab {
namespace {

ImU32 colourOf(const plot::Rgba& c) { return IM_COL32(c.r, c.g, c.b, c.a); }

/// The mouse in the plot's units: 0..1 across the data area, y up.
struct MouseUnits {
  double x, y;
};
MouseUnits mouseUnits(const plot::Picture& p, ImVec2 origin) {
  const ImVec2 m = ImGui::GetIO().MousePos;
  const plot::Box& a = p.data_area;
  return {(m.x - origin.x - a.x0) / (a.x1 - a.x0), (origin.y + a.y1 - m.y) / (a.y1 - a.y0)};
}

/// The row of `x` (sorted) nearest `t`.
std::size_t nearestRow(const std::vector<double>& x, double t) {
  const auto at = std::lower_bound(x.begin(), x.end(), t);
  if (at == x.end()) return x.empty() ? 0 : x.size() - 1;
  if (at != x.begin() && t - *(at - 1) < *at - t) return static_cast<std::size_t>(at - x.begin()) - 1;
  return static_cast<std::size_t>(at - x.begin());
}

void hoverReadout(const plot::Figure& figure, double t) {
  ImGui::BeginTooltip();
  ImGui::Text("t = %.3f s", t);
  for (const plot::Series& s : figure.series) {
    if (!s.visible || !s.x || !s.y || s.x->empty()) continue;
    const std::size_t row = std::min(nearestRow(*s.x, t), s.y->size() - 1);
    const plot::YAxis& axis = figure.axes[static_cast<std::size_t>(s.axis)];
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colourOf(s.colour)), "%s = %.6g %s", s.name.c_str(), (*s.y)[row],
                       axis.unit.c_str());
  }
  ImGui::TextDisabled("wheel: zoom time, Shift+wheel: zoom y, right drag: pan, Ctrl+drag: box, double-click: fit");
  ImGui::EndTooltip();
}

/// Ctrl+drag a box: drawn while dragged, zoomed into on release (a box under 4 px is a click).
bool boxZoom(const plot::Picture& p, const plot::View& view, PlotInteraction& interaction, ImVec2 origin,
             bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  if (hovered && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
    interaction.box_from = plot::Point{io.MousePos.x, io.MousePos.y};
  if (!interaction.box_from) return false;
  const ImVec2 from(interaction.box_from->x, interaction.box_from->y);
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    ImGui::GetWindowDrawList()->AddRect(from, io.MousePos, IM_COL32(60, 120, 220, 255));
    return true;
  }
  interaction.box_from.reset();
  if (std::abs(io.MousePos.x - from.x) < 4.0f && std::abs(io.MousePos.y - from.y) < 4.0f) return true;
  const plot::Box& a = p.data_area;
  auto unitX = [&](float px) { return (px - origin.x - a.x0) / (a.x1 - a.x0); };
  auto unitY = [&](float py) { return (origin.y + a.y1 - py) / (a.y1 - a.y0); };
  plot::View zoomed = view;
  zoomed.x = between(view.x, unitX(from.x), unitX(io.MousePos.x));
  for (plot::AxisRange& y : zoomed.y) y = between(y, unitY(from.y), unitY(io.MousePos.y));
  interaction.zoom = zoomed;
  return true;
}

/// Wheel zoom (time, or y with Shift) about the mouse, and right-drag pan.
void wheelAndPan(const plot::Picture& p, const plot::View& view, PlotInteraction& interaction, ImVec2 origin,
                 bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  const MouseUnits at = mouseUnits(p, origin);
  if (hovered && io.MouseWheel != 0.0f) {
    plot::View zoomed = view;
    const double factor = std::pow(0.85, io.MouseWheel);
    if (io.KeyShift) {
      for (plot::AxisRange& y : zoomed.y) y = zoomAbout(y, factor, at.y);
    } else {
      zoomed.x = zoomAbout(view.x, factor, at.x);
    }
    interaction.zoom = zoomed;
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Right) &&
      (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    plot::View panned = view;
    panned.x = panBy(view.x, -io.MouseDelta.x / (p.data_area.x1 - p.data_area.x0));
    for (plot::AxisRange& y : panned.y) y = panBy(y, io.MouseDelta.y / (p.data_area.y1 - p.data_area.y0));
    interaction.zoom = panned;
  }
}

}  // namespace

plot::TextMetrics imguiTextMetrics() {
  return {[](const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; }, ImGui::GetTextLineHeight()};
}

void paintPlot(ImDrawList& draw, const plot::Picture& p, ImVec2 origin) {
  auto at = [&](float x, float y) { return ImVec2(origin.x + x, origin.y + y); };
  for (std::size_t k = 0; k < p.boxes.size(); ++k) {
    const plot::FilledBox& b = p.boxes[k];
    // The data area (the second box) in the light theme is the background's opaque white: drawn
    // again, it would add nothing but a pass over its pixels.
    if (k == 1 && b.colour == p.boxes.front().colour && b.colour.a == 255) continue;
    draw.AddRectFilled(at(b.box.x0, b.box.y0), at(b.box.x1, b.box.y1), colourOf(b.colour));
  }
  std::vector<ImVec2> points;
  for (const plot::Polyline& line : p.lines) {
    points.clear();
    for (const plot::Point& point : line.points) points.push_back(at(point.x, point.y));
    if (line.clipped) draw.PushClipRect(at(p.data_area.x0, p.data_area.y0), at(p.data_area.x1, p.data_area.y1), true);
    draw.AddPolyline(points.data(), static_cast<int>(points.size()), colourOf(line.colour), 0, line.width);
    if (line.clipped) draw.PopClipRect();
  }
  for (const plot::Text& t : p.texts) draw.AddText(at(t.top_left.x, t.top_left.y), colourOf(t.colour), t.text.c_str());
}

plot::Figure withHiddenSeries(plot::Figure figure, const PlotInteraction& interaction) {
  for (plot::Series& s : figure.series) s.visible = !interaction.hidden.count(s.name);
  figure.highlighted = interaction.hovered;
  return figure;
}

plot::View shownView(const plot::Figure& figure, const PlotInteraction& interaction) {
  if (interaction.zoom && interaction.zoom->y.size() == figure.axes.size()) return *interaction.zoom;
  return plot::fitView(figure);
}

std::optional<double> plotWidget(const char* id, const plot::Figure& shown, PlotInteraction& interaction, ImVec2 size,
                                 bool light) {
  const plot::Figure figure = withHiddenSeries(shown, interaction);
  if (interaction.zoom && interaction.zoom->y.size() != figure.axes.size())
    interaction.zoom.reset();  // another robot's plot
  ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  ImGui::SetItemUsingMouseWheel();
  const ImVec2 origin = ImGui::GetItemRectMin();
  const bool hovered = ImGui::IsItemHovered();
  const plot::View view = shownView(figure, interaction);
  const plot::Picture picture = layoutPlot(figure, view, size.x, size.y, imguiTextMetrics(), plotTheme(light));
  paintPlot(*ImGui::GetWindowDrawList(), picture, origin);
  interaction.legend.clear();
  for (std::size_t k = 0; k < picture.legend_entries.size(); ++k) {
    const plot::Box& b = picture.legend_entries[k];
    interaction.legend.push_back(
        {figure.series[k].name, {origin.x + b.x0, origin.y + b.y0, origin.x + b.x1, origin.y + b.y1}});
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    interaction.zoom.reset();
    return std::nullopt;
  }
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  interaction.hovered.clear();
  for (std::size_t k = 0; k < picture.legend_entries.size(); ++k) {
    if (!picture.legend_entries[k].contains(mouse.x - origin.x, mouse.y - origin.y)) continue;
    if (hovered) interaction.hovered = figure.series[k].name;
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      const std::string& name = figure.series[k].name;
      if (!interaction.hidden.erase(name)) interaction.hidden.insert(name);
    }
    if (hovered)
      ImGui::SetTooltip("click to %s %s", figure.series[k].visible ? "hide" : "show", figure.series[k].name.c_str());
    return std::nullopt;
  }
  if (boxZoom(picture, view, interaction, origin, hovered)) return std::nullopt;
  wheelAndPan(picture, view, interaction, origin, hovered);
  const double t = view.x.fromUnit(std::clamp(mouseUnits(picture, origin).x, 0.0, 1.0));
  if (hovered) hoverReadout(figure, t);
  if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) return t;
  return std::nullopt;
}

}  // namespace kinelab
