// Where the 3-D view's caption goes: its glyph size (a large UI scale in a small view shrinks it
// rather than covering the arm), its lines wrapped to the view (never cut off), and its panel in
// the chosen corner. The renderer draws what layoutCaption says; framing asks captionHeightShare
// how much of the view's height to leave free for it, without a font at hand.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "glyph_atlas.hpp"
#include "view_vocabulary.hpp"

namespace kinelab {

/// The caption's glyph height for `lines` lines asked for at `wanted_px` in a view `view_height`
/// px high: at most a third of the view's height for all of them, at least 10 px.
float captionPixels(float wanted_px, std::size_t lines, float view_height);

struct CaptionLayout {
  std::vector<std::string> lines;           ///< wrapped to the view's width
  std::vector<Eigen::Vector2f> line_boxes;  ///< each line's top-left corner, px from the view's top-left
  Eigen::Vector2f lo = Eigen::Vector2f::Zero(), hi = Eigen::Vector2f::Zero();  ///< its panel; empty: no caption
};

/// `text` laid out with `font` (at captionPixels' size) in a view of `viewport` px, in `corner`.
CaptionLayout layoutCaption(const std::vector<std::string>& text, const GlyphAtlas& font,
                            const Eigen::Vector2f& viewport, CaptionCorner corner);

/// The share of the view's height the caption's panel takes, margins included, estimated from
/// the characters in each line (DejaVu Sans averages under 0.6 of its glyph height per character
/// of a caption; its lines are 1.17 apart): what framing keeps free. 0 without a caption.
double captionHeightShare(const std::vector<std::string>& text, float wanted_px, const Eigen::Vector2f& viewport);

}  // namespace kinelab
