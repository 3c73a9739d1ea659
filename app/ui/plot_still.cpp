// Headless plots: ImGui's draw list on an EGL target, or SVG measured with the glyph atlas.
#include "plot_still.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cmath>

#include "font_file.hpp"
#include "gl_api.hpp"
#include "glyph_atlas.hpp"
#include "headless_platform.hpp"
#include "imgui_layer.hpp"
#include "offscreen_target.hpp"
#include "plot_widget.hpp"
#include "svg_writer.hpp"

namespace kinelab {

Image drawPlotOffscreen(const plot::Figure& figure, const plot::View& view, const PlotStillRequest& request) {
  const float width = static_cast<float>(request.width), height = static_cast<float>(request.height);
  const plot::Picture picture = layoutPlot(figure, view, width, height, imguiTextMetrics(), plotTheme(request.light));
  // A draw list of its own, outside the frame's windows, handed to the backend as the only list.
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  list.PushClipRect(ImVec2(0.0f, 0.0f), ImVec2(width, height));
  paintPlot(list, picture, ImVec2(0.0f, 0.0f));
  ImDrawList* lists[] = {&list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list.VtxBuffer.Size;
  data.TotalIdxCount = list.IdxBuffer.Size;
  data.DisplayPos = ImVec2(0.0f, 0.0f);
  data.DisplaySize = ImVec2(width, height);
  data.FramebufferScale = ImVec2(1.0f, 1.0f);
  OffscreenTarget target(request.width, request.height, 1);
  target.bind();
  glViewport(0, 0, request.width, request.height);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  return readFramebuffer(target.framebuffer(), request.width, request.height);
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
