// A laid-out formula as drawing primitives in pixels (y down, the top-left corner at 0, 0): glyph
// runs of one size each, filled rules (fraction bars, accents), strokes (tall brackets, roots), and
// the boxes of the indexed symbols (q₁, a₂, T₀³) that a panel lights up under the mouse.
#pragma once

#include <string>
#include <vector>

#include "plot_picture.hpp"

namespace kinelab::typeset {

using plot::Box;
using plot::Point;

struct GlyphRun {
  Point top_left;      ///< of the run's line box (the ascent above the baseline)
  float baseline = 0;  ///< y of the baseline
  float size_px = 0;   ///< the font's pixel height, ascender to descender
  std::string text;    ///< UTF-8
};

struct Stroke {
  std::vector<Point> points;
  float width = 1.0f;
};

/// A symbol with an index (q₁, a₂, c₂₃, T₀³): what it names and where it is.
struct IndexedSymbol {
  Box box;
  std::string symbol;       ///< "q", "θ", "T"
  std::string subscript;    ///< "1", "23", "0"
  std::string superscript;  ///< "3" for T₀³, else empty
};

struct MathPicture {
  float width = 0, height = 0;
  float baseline = 0;  ///< of the formula's main line, from the top
  std::vector<GlyphRun> glyphs;
  std::vector<Box> rules;  ///< filled
  std::vector<Stroke> strokes;
  std::vector<IndexedSymbol> symbols;
};

}  // namespace kinelab::typeset
