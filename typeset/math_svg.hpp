// A laid-out formula as a standalone SVG document, for handouts and slides (it scales without blur).
#pragma once

#include <string>

#include "math_picture.hpp"
#include "svg_writer.hpp"

namespace kinelab::typeset {

struct SvgStyle {
  plot::Rgba ink{20, 20, 20, 255};
  plot::Rgba background{255, 255, 255, 255};
  float margin_px = 8.0f;  ///< around the formula
  std::string font_family = "DejaVu Sans, sans-serif";
  /// SVG's font-size is the em; a glyph run's size is the font's ascender-to-descender height.
  float em_per_size = plot::kEmPerPixelHeight;
};

/// The SVG of `picture` on its background, `style.margin_px` on every side.
std::string toSvg(const MathPicture& picture, const SvgStyle& style = {});

}  // namespace kinelab::typeset
