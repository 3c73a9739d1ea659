// A lesson's caption laid out: its words and its $...$ maths (typeset) in one flow, wrapped at a
// width, each line's pieces on one baseline; then painted with a draw list.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "math_picture.hpp"

struct ImFont;
struct ImDrawList;

namespace kinelab {

/// No ImGui type inside: the app's state keeps one, laid out once per caption and size.
struct LaidCaption {
  struct Piece {
    float x = 0, y = 0;  ///< the piece's top-left, from the caption's
    std::string text;    ///< a run of words; empty for maths
    std::optional<typeset::MathPicture> math;
  };
  std::vector<Piece> pieces;
  float width = 0, height = 0;
  std::string source;  ///< what was laid out, at what font size and width: laid out again when one changes
  float px = 0, wrap = 0;
};

/// `caption` (text with $...$ maths, newlines kept) in `font`, wrapped at `width` px. Maths that
/// does not read is shown as its source text (a lesson file's was checked when it was read).
LaidCaption layCaption(const std::string& caption, ImFont* font, float width);

/// The laid-out caption with its top-left at (x, y), in `ink` (ImGui's packed colour).
void paintCaption(ImDrawList& draw, const LaidCaption& caption, float x, float y, ImFont* font, unsigned ink);

}  // namespace kinelab
