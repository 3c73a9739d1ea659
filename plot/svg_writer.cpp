// SVG writing: rectangles, clipped polylines and escaped text, in the picture's pixel coordinates.
#include "svg_writer.hpp"

#include <cstdio>
#include <sstream>

namespace kinelab::plot {

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // Control characters have no place in XML 1.0 text.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;
    }
  }
  return out;
}

namespace {

/// fill="rgb(...)" fill-opacity="..." (or stroke=...).
std::string paint(const char* property, const Rgba& c) {
  char text[96];
  std::snprintf(text, sizeof text, "%s=\"rgb(%d,%d,%d)\" %s-opacity=\"%.3f\"", property, c.r, c.g, c.b, property,
                c.a / 255.0);
  return text;
}

}  // namespace

std::string toSvg(const Picture& p, float font_px, const std::string& font_family) {
  std::ostringstream svg;
  svg.precision(6);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << p.width << "\" height=\"" << p.height
      << "\" viewBox=\"0 0 " << p.width << ' ' << p.height << "\">\n"
      << "<defs><clipPath id=\"data\"><rect x=\"" << p.data_area.x0 << "\" y=\"" << p.data_area.y0 << "\" width=\""
      << p.data_area.x1 - p.data_area.x0 << "\" height=\"" << p.data_area.y1 - p.data_area.y0
      << "\"/></clipPath></defs>\n";
  for (const FilledBox& b : p.boxes)
    svg << "<rect x=\"" << b.box.x0 << "\" y=\"" << b.box.y0 << "\" width=\"" << b.box.x1 - b.box.x0 << "\" height=\""
        << b.box.y1 - b.box.y0 << "\" " << paint("fill", b.colour) << "/>\n";
  for (const Polyline& l : p.lines) {
    svg << "<polyline fill=\"none\" " << paint("stroke", l.colour) << " stroke-width=\"" << l.width
        << "\" stroke-linejoin=\"round\"" << (l.clipped ? " clip-path=\"url(#data)\"" : "") << " points=\"";
    for (const Point& point : l.points) svg << point.x << ',' << point.y << ' ';
    svg << "\"/>\n";
  }
  // SVG places text by its baseline, the ascent below the top, and sizes it by its em.
  for (const Text& t : p.texts)
    svg << "<text x=\"" << t.top_left.x << "\" y=\"" << t.top_left.y + kAscentPerPixelHeight * font_px
        << "\" font-family=\"" << xmlEscaped(font_family) << "\" font-size=\"" << kEmPerPixelHeight * font_px << "\" "
        << paint("fill", t.colour) << ">" << xmlEscaped(t.text) << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace kinelab::plot
