// Headless plots: ImGui's draw list on an EGL target, or SVG measured with the glyph atlas.
#include "plot_still.hpp"

#include <imgui.h>

#include <cmath>

#include "font_file.hpp"
#include "glyph_atlas.hpp"
#include "headless_platform.hpp"
#include "imgui_layer.hpp"
#include "offscreen_draw.hpp"
#include "plot_widget.hpp"
#include "svg_writer.hpp"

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

std::string plotSvg(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request) {
  const float pixels = uiFontPixels(request.ui_scale);
  const std::optional<std::string> font = findFontFile();
  const GlyphAtlas atlas = font ? GlyphAtlas::fromFontFile(*font, pixels) : GlyphAtlas::builtIn(pixels);
  const plot::TextMetrics metrics{[&](const std::string& text) { return atlas.textWidth(text); }, pixels};
  const plot::Picture picture = layoutPlot(figure, view, static_cast<float>(request.width),
                                           static_cast<float>(request.height), metrics, plotTheme(request.light));
  return plot::toSvg(picture, pixels);
}

}  // namespace kinelab
