// Headless plots: ImGui's draw list on an EGL target.
#include "plot_still.hpp"

#include <imgui.h>

#include "headless_platform.hpp"
#include "imgui_layer.hpp"
#include "offscreen_draw.hpp"
#include "plot_widget.hpp"

namespace kinelab {

Image drawPlotOffscreen(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request) {
  const plot::Picture picture =
      layoutPlot(figure, view, static_cast<float>(request.width), static_cast<float>(request.height),
                 imguiTextMetrics(), plotTheme(request.light));
  return drawOffscreen(request.width, request.height,
                       [&](ImDrawList& list) { paintPlot(list, picture, ImVec2(0.0f, 0.0f)); });
}

Image renderPlotPng(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request) {
  HeadlessPlatform platform(request.width, request.height, 1);
  ImGuiLayer imgui(nullptr, request.ui_scale, request.light);
  imgui.newFrame(request.width, request.height, 0.0);  // uploads the font
  imgui.render();
  return drawPlotOffscreen(figure, view, request);
}

}  // namespace kinelab
