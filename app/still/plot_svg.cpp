// SVG plots measured with the glyph atlas of the panels' font.
#include "plot_svg.hpp"

#include "font_file.hpp"
#include "glyph_atlas.hpp"
#include "svg_writer.hpp"
#include "ui_font.hpp"

namespace kinelab {

plot::Theme plotTheme(bool light) { return light ? plot::Theme::light() : plot::Theme::dark(); }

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
