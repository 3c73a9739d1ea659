// A plot picture as a standalone SVG document (for handouts and slides: it scales without blur).
#pragma once

#include <string>

#include "plot_picture.hpp"

namespace kinelab::plot {

/// DejaVu Sans, the font Kinelab lays its text out in, in SVG's terms: the em (SVG's font-size) and
/// the ascent (baseline below the top) as fractions of the pixel height, ascender to descender,
/// that sizes its glyphs in the app and the glyph atlas (units per em 2048, ascender 1901,
/// descender 483).
inline constexpr float kEmPerPixelHeight = 2048.0f / 2384.0f;
inline constexpr float kAscentPerPixelHeight = 1901.0f / 2384.0f;

/// `text` as XML character data or an attribute's value: & < > " escaped, control characters dropped.
std::string xmlEscaped(const std::string& text);

/// The SVG of `picture`, `font_px` high text (ascender to descender, as laid out) in `font_family`. Texts are escaped
/// for XML; polylines marked clipped are clipped to the data area.
std::string toSvg(const Picture& picture, float font_px, const std::string& font_family = "DejaVu Sans, sans-serif");

}  // namespace kinelab::plot
