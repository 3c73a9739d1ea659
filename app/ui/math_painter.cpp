// Painting a laid-out formula: rules and strokes first, glyph runs over them.
#include "math_painter.hpp"

#include <cfloat>
#include <vector>

namespace kinelab {

typeset::FontMetrics imguiMathMetrics(ImFont* font) {
  typeset::FontMetrics metrics;
  metrics.advance = [font](std::string_view text) {
    return font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, text.data(), text.data() + text.size()).x /
           font->FontSize;
  };
  metrics.ascent = font->Ascent / font->FontSize;
  metrics.descent = -font->Descent / font->FontSize;
  return metrics;
}

void paintMath(ImDrawList& draw, const typeset::MathPicture& picture, ImVec2 origin, ImFont* font, ImU32 ink) {
  for (const typeset::Box& b : picture.rules)
    draw.AddRectFilled(ImVec2(origin.x + b.x0, origin.y + b.y0), ImVec2(origin.x + b.x1, origin.y + b.y1), ink);
  std::vector<ImVec2> points;
  for (const typeset::Stroke& s : picture.strokes) {
    points.clear();
    for (const typeset::Point& p : s.points) points.emplace_back(origin.x + p.x, origin.y + p.y);
    draw.AddPolyline(points.data(), static_cast<int>(points.size()), ink, 0, s.width);
  }
  for (const typeset::GlyphRun& g : picture.glyphs)
    draw.AddText(font, g.size_px, ImVec2(origin.x + g.top_left.x, origin.y + g.top_left.y), ink, g.text.data(),
                 g.text.data() + g.text.size());
}

int symbolAt(const typeset::MathPicture& picture, ImVec2 origin, ImVec2 point) {
  for (std::size_t k = 0; k < picture.symbols.size(); ++k)
    if (picture.symbols[k].box.contains(point.x - origin.x, point.y - origin.y)) return static_cast<int>(k);
  return -1;
}

}  // namespace kinelab
