// TeX's layout, simplified, of a Node tree: atoms spaced by their classes (binary operators,
// relations, functions, punctuation), scripts at 70 %, fractions on the maths axis, matrices
// centred on it with grown brackets, aligned columns at their = signs.
#pragma once

#include <functional>
#include <string_view>

#include "math_node.hpp"
#include "math_picture.hpp"

namespace kinelab::typeset {

/// The font as the layout needs it, in units of the font's pixel height (ascender to descender).
struct FontMetrics {
  std::function<float(std::string_view)> advance;  ///< a UTF-8 run's advance width at a height of 1
  float ascent = 0.8f;                             ///< above the baseline (DejaVu Sans: 0.80)
  float descent = 0.2f;                            ///< below it
};

/// `formula` laid out at `size_px` (the main line's font height). Scripts and fractions shrink to
/// no less than half of it.
MathPicture layoutMath(const Node& formula, const FontMetrics& font, float size_px);

}  // namespace kinelab::typeset
