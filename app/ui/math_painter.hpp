// Typeset formulas in ImGui: the typesetter's metrics from an ImGui font, and a laid-out formula
// painted with a draw list (the Derivation pane, its PNG export; the lessons' captions later).
#pragma once

#include <imgui.h>

#include "math_layout.hpp"

namespace kinelab {

/// `font`'s metrics for the typesetter (its advances at its own size, scaled to a height of 1).
typeset::FontMetrics imguiMathMetrics(ImFont* font);

/// `picture` with its top-left corner at `origin`, in `ink`, its glyphs from `font` (the one it
/// was laid out with).
void paintMath(ImDrawList& draw, const typeset::MathPicture& picture, ImVec2 origin, ImFont* font, ImU32 ink);

/// The indexed symbol of `picture` (drawn at `origin`) under `point`, or -1.
int symbolAt(const typeset::MathPicture& picture, ImVec2 origin, ImVec2 point);

}  // namespace kinelab
