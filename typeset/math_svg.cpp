// SVG writing of a formula: text by its baseline, rules as rectangles, strokes as polylines.
#include "math_svg.hpp"

#include <cstdio>
#include <sstream>

#include "svg_writer.hpp"

namespace kinelab::typeset {
namespace {

std::string rgb(const plot::Rgba& c) {
  char text[32];
  std::snprintf(text, sizeof text, "rgb(%d,%d,%d)", c.r, c.g, c.b);
  return text;
}

}  // namespace

std::string toSvg(const MathPicture& p, const SvgStyle& style) {
  const float m = style.margin_px, width = p.width + 2 * m, height = p.height + 2 * m;
  const std::string ink = rgb(style.ink);
  std::ostringstream svg;
  svg.precision(6);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"" << rgb(style.background) << "\"/>\n"
      << "<g transform=\"translate(" << m << ' ' << m << ")\" fill=\"" << ink << "\" font-family=\""
      << plot::xmlEscaped(style.font_family) << "\">\n";
  for (const Box& b : p.rules)
    svg << "<rect x=\"" << b.x0 << "\" y=\"" << b.y0 << "\" width=\"" << b.x1 - b.x0 << "\" height=\"" << b.y1 - b.y0
        << "\"/>\n";
  for (const Stroke& s : p.strokes) {
    svg << "<polyline fill=\"none\" stroke=\"" << ink << "\" stroke-width=\"" << s.width
        << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
    for (const Point& point : s.points) svg << point.x << ',' << point.y << ' ';
    svg << "\"/>\n";
  }
  for (const GlyphRun& g : p.glyphs)
    svg << "<text x=\"" << g.top_left.x << "\" y=\"" << g.baseline << "\" font-size=\"" << g.size_px * style.em_per_size
        << "\" xml:space=\"preserve\">" << plot::xmlEscaped(g.text) << "</text>\n";
  svg << "</g>\n</svg>\n";
  return svg.str();
}

}  // namespace kinelab::typeset
