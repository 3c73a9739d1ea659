// The panels' text size, shared by the ImGui panels and the plots drawn without them (SVG).
#pragma once

namespace kinelab {

/// The panels' glyph height at this UI scale, px (16 px DejaVu Sans at scale 1, rounded to whole pixels).
float uiFontPixels(float scale);

}  // namespace kinelab
