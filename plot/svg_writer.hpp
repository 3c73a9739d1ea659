// A plot picture as a standalone SVG document (for handouts and slides: it scales without blur).
#pragma once

#include <string>

#include "plot_picture.hpp"

namespace kinelab::plot {

/// `text` as XML character data or an attribute's value: & < > " escaped, control characters dropped.
std::string xmlEscaped(const std::string& text);

/// The SVG of `picture`, `font_px` high text in `font_family`. Texts are escaped for XML; polylines
/// marked clipped are clipped to the data area.
std::string toSvg(const Picture& picture, float font_px, const std::string& font_family = "DejaVu Sans, sans-serif");

}  // namespace kinelab::plot
