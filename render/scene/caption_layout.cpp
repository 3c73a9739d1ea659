// The caption's size, lines and panel: measured with the font, or estimated without it for framing.
#include "caption_layout.hpp"

#include <algorithm>
#include <cmath>

namespace kinelab {
namespace {

/// The panel's margin around the text, and the gap between the panel and the view's edge (half
/// of it), for glyphs `px` high.
float marginFor(float px) { return std::round(0.75f * px); }

/// The panel's height for `lines` lines `line_height` apart: half a margin above the text, a
/// quarter under it. Both the layout and the estimate use it, so they stay in step.
float panelHeight(float line_height, float lines, float margin) {
  return margin / 2 + line_height * lines + margin / 4;
}

constexpr float kEstimatedAdvance = 0.6f;      // of the glyph height, per character
constexpr float kEstimatedLineHeight = 1.17f;  // of the glyph height

}  // namespace

float captionPixels(float wanted_px, std::size_t lines, float view_height) {
  const float most = view_height / (3.0f * 1.2f * static_cast<float>(std::max<std::size_t>(lines, 1)) + 1.0f);
  return std::max(10.0f, std::min(wanted_px, most));
}

CaptionLayout layoutCaption(const std::vector<std::string>& text, const GlyphAtlas& font,
                            const Eigen::Vector2f& viewport, CaptionCorner corner) {
  CaptionLayout layout;
  if (text.empty()) return layout;
  const float margin = marginFor(font.pixelHeight());
  for (const std::string& line : text)
    for (std::string& part : font.wrap(line, viewport.x() - 2.0f * margin)) layout.lines.push_back(std::move(part));
  float widest = 0.0f;
  for (const std::string& line : layout.lines) widest = std::max(widest, font.textWidth(line));
  // The panel: half a margin around the text on the sides and the top, a quarter under it.
  const float lines = static_cast<float>(layout.lines.size());
  const Eigen::Vector2f size(widest + margin, panelHeight(font.lineHeight(), lines, margin));
  const bool left = corner == CaptionCorner::TopLeft || corner == CaptionCorner::BottomLeft;
  layout.lo = Eigen::Vector2f(left ? margin / 2 : viewport.x() - margin / 2 - size.x(),
                              isTopCorner(corner) ? margin / 2 : viewport.y() - margin / 2 - size.y());
  layout.hi = layout.lo + size;
  for (std::size_t k = 0; k < layout.lines.size(); ++k)
    layout.line_boxes.push_back(layout.lo +
                                Eigen::Vector2f(margin / 2, margin / 2 + font.lineHeight() * static_cast<float>(k)));
  return layout;
}

double captionHeightShare(const std::vector<std::string>& text, float wanted_px, const Eigen::Vector2f& viewport) {
  if (text.empty() || viewport.y() <= 0.0f) return 0.0;
  const float px = captionPixels(wanted_px, text.size(), viewport.y());
  const float margin = marginFor(px);
  const float room = std::max(viewport.x() - 2.0f * margin, px);
  double lines = 0.0;
  for (const std::string& line : text)
    lines += std::max(1.0, std::ceil(static_cast<double>(decodeUtf8(line).size()) * kEstimatedAdvance * px / room));
  const double panel = panelHeight(kEstimatedLineHeight * px, static_cast<float>(lines), margin);
  return std::min((panel + margin / 2) / static_cast<double>(viewport.y()),
                  0.5);  // half the view stays the arm's whatever the text
}

}  // namespace kinelab
