// A font rasterised once at one pixel size into a coverage bitmap, with each glyph's place in it:
// the 3-D view's labels and caption are drawn from it as textured quads. No GL here (the renderer
// uploads the bitmap), so layout and measurement are testable without a GPU.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace kinelab {

/// One glyph's rectangle on screen (pixels, y down) and in the atlas (texture coordinates in [0, 1]).
struct GlyphQuad {
  Eigen::Vector2f screen_min, screen_max;
  Eigen::Vector2f uv_min, uv_max;
};

/// The code points every atlas holds (atlas_ranges.inc): printable ASCII, Latin-1, Greek letters,
/// general punctuation, super- and subscripts, arrows and mathematical operators. Others are
/// drawn as '?'.
const std::u32string& atlasCodePoints();

/// UTF-8 to code points; a malformed byte becomes U+FFFD (drawn as '?'), never a crash.
std::u32string decodeUtf8(std::string_view text);

/// Whether the atlases hold `code_point` (atlasCodePoints).
bool atlasHolds(char32_t code_point);
/// The first character of `text` (UTF-8) that would be drawn as '?' (a malformed byte: U+FFFD);
/// none if all can be drawn.
std::optional<char32_t> firstMissingGlyph(std::string_view text);
/// A code point as UTF-8.
std::string encodeUtf8(char32_t code_point);
/// What the status line says of a character drawn as '?': it, its code point, and what the font holds.
std::string missingGlyphNotice(char32_t code_point);

class GlyphAtlas {
 public:
  /// Rasterises the TrueType/OpenType font in `font_path` with glyphs `pixel_height` px from
  /// ascender to descender (4 .. 256). Throws std::runtime_error naming the file when it cannot be
  /// read or is not a font.
  static GlyphAtlas fromFontFile(const std::string& font_path, float pixel_height);
  /// The fallback when no font file is found: stb_easy_font's bitmap glyphs (ASCII only), scaled
  /// by a whole factor to about `pixel_height`.
  static GlyphAtlas builtIn(float pixel_height);

  int width() const { return width_; }
  int height() const { return height_; }
  /// width x height coverage values, row by row from the top.
  const std::vector<std::uint8_t>& coverage() const { return coverage_; }
  /// Distance between baselines of successive lines, px.
  float lineHeight() const { return line_height_; }
  float pixelHeight() const { return pixel_height_; }
  /// Advance width of `text` (UTF-8) on one line, px.
  float textWidth(std::string_view text) const;
  /// `text` broken at spaces into lines no wider than `max_width` px where it can be (a word wider
  /// than that keeps a line of its own).
  std::vector<std::string> wrap(const std::string& text, float max_width) const;
  /// Appends the quads of `text` (UTF-8, one line) whose line box starts at `top_left`.
  void layout(std::string_view text, const Eigen::Vector2f& top_left, std::vector<GlyphQuad>& quads) const;

 private:
  struct Glyph {
    float x0, y0, x1, y1;            ///< in the atlas, px
    float left, top, right, bottom;  ///< relative to the pen on the baseline, px
    float advance;
  };
  const Glyph& glyph(char32_t code_point) const;

  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> coverage_;
  std::unordered_map<char32_t, Glyph> glyphs_;
  float pixel_height_ = 0.0f, ascent_ = 0.0f, line_height_ = 0.0f;
};

}  // namespace kinelab
