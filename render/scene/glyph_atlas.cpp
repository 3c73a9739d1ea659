// Bakes a glyph atlas with stb_truetype's packer (or from stb_easy_font's quads) and lays out text.
#include "glyph_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC  // private to this file: Dear ImGui links its own copy
#include <stb_truetype.h>
#include <stb_easy_font.h>

namespace kinelab {
namespace {

constexpr float kMinPixelHeight = 4.0f, kMaxPixelHeight = 256.0f;
constexpr int kMaxAtlasSide = 4096;
constexpr std::streamoff kMaxFontBytes = 64 << 20;  // the largest CJK fonts are ~20 MiB
constexpr char32_t kReplacement = U'\uFFFD';

std::u32string makeCodePoints() {
  std::u32string points;
  auto addRange = [&](char32_t first, char32_t last) {
    for (char32_t c = first; c <= last; ++c) points.push_back(c);
  };
#define KINELAB_ATLAS_RANGE(first, last) addRange(first, last);
#include "atlas_ranges.inc"
#undef KINELAB_ATLAS_RANGE
  return points;
}

std::vector<unsigned char> readFontBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open the font file");
  const std::streamoff size = in.tellg();
  if (size <= 0 || size > kMaxFontBytes)
    throw std::runtime_error(path + ": a font file of " + std::to_string(size) + " bytes");
  in.seekg(0);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw std::runtime_error(path + ": cannot read the font file");
  return bytes;
}

void requirePixelHeight(float pixel_height) {
  if (!(pixel_height >= kMinPixelHeight && pixel_height <= kMaxPixelHeight))
    throw std::invalid_argument("glyph atlas: pixel height " + std::to_string(pixel_height) + " outside 4 .. 256");
}

}  // namespace

const std::u32string& atlasCodePoints() {
  static const std::u32string points = makeCodePoints();
  return points;
}

namespace {

/// The character at byte `i` of `text` and its length in bytes (a malformed byte: U+FFFD, 1).
std::pair<char32_t, std::size_t> decodeAt(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
  if (length == 0 || i + length > text.size()) return {kReplacement, 1};
  char32_t code = length == 1 ? lead : lead & (0x7F >> length);
  for (int k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if ((next >> 6) != 0x2) return {kReplacement, 1};
    code = (code << 6) | (next & 0x3F);
  }
  // An overlong form, a surrogate or a value past U+10FFFF is malformed too.
  constexpr char32_t kShortest[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kShortest[length] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return {kReplacement, 1};
  return {code, static_cast<std::size_t>(length)};
}

}  // namespace

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decodeAt(text, i);
    out.push_back(code);
    i += length;
  }
  return out;
}

bool atlasHolds(char32_t code_point) {
  const std::u32string& points = atlasCodePoints();
  return std::binary_search(points.begin(), points.end(), code_point);
}

std::optional<char32_t> firstMissingGlyph(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decodeAt(text, i);
    if (!atlasHolds(code) && code != U'\n' && code != U'\t')
      return code;  // line breaks and tabs are laid out, not drawn
    i += length;
  }
  return std::nullopt;
}

std::string encodeUtf8(char32_t c) {
  if (c < 0x80) return std::string(1, static_cast<char>(c));
  if (c < 0x800) return {static_cast<char>(0xC0 | (c >> 6)), static_cast<char>(0x80 | (c & 0x3F))};
  if (c < 0x10000)
    return {static_cast<char>(0xE0 | (c >> 12)), static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
            static_cast<char>(0x80 | (c & 0x3F))};
  return {static_cast<char>(0xF0 | (c >> 18)), static_cast<char>(0x80 | ((c >> 12) & 0x3F)),
          static_cast<char>(0x80 | ((c >> 6) & 0x3F)), static_cast<char>(0x80 | (c & 0x3F))};
}

std::string missingGlyphNotice(char32_t code_point) {
  if (code_point == kReplacement)  // what a malformed byte, or a character past U+FFFF typed into ImGui, becomes
    return "a character that is not valid UTF-8, or lies past U+FFFF (an emoji?), is not among the font's characters: "
           "it shows as '?'";
  char hex[16];
  std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(code_point));
  return "'" + encodeUtf8(code_point) + "' (" + hex +
         ") is not among the font's characters (Latin-1, Greek, punctuation, super- and subscripts, arrows, "
         "mathematical operators): it shows as '?'";
}

GlyphAtlas GlyphAtlas::fromFontFile(const std::string& font_path, float pixel_height) {
  requirePixelHeight(pixel_height);
  const std::vector<unsigned char> bytes = readFontBytes(font_path);
  stbtt_fontinfo font;
  const int offset = stbtt_GetFontOffsetForIndex(bytes.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&font, bytes.data(), offset))
    throw std::runtime_error(font_path + ": not a TrueType or OpenType font");
  GlyphAtlas atlas;
  atlas.pixel_height_ = pixel_height;
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&font, &ascent, &descent, &gap);
  const float scale = stbtt_ScaleForPixelHeight(&font, pixel_height);
  atlas.ascent_ = std::round(static_cast<float>(ascent) * scale);
  atlas.line_height_ = std::round(static_cast<float>(ascent - descent + gap) * scale);

  const std::u32string& points = atlasCodePoints();
  std::vector<int> codes(points.begin(), points.end());
  std::vector<stbtt_packedchar> packed(points.size());
  // The smallest square atlas the glyphs fit in, doubling from 256 px.
  for (int side = 256; side <= kMaxAtlasSide; side *= 2) {
    atlas.coverage_.assign(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), 0);
    stbtt_pack_context context;
    if (!stbtt_PackBegin(&context, atlas.coverage_.data(), side, side, 0, 1, nullptr))
      throw std::runtime_error("glyph atlas: out of memory");
    stbtt_pack_range range{};
    range.font_size = pixel_height;
    range.array_of_unicode_codepoints = codes.data();
    range.num_chars = static_cast<int>(codes.size());
    range.chardata_for_range = packed.data();
    const int fitted = stbtt_PackFontRanges(&context, bytes.data(), 0, &range, 1);
    stbtt_PackEnd(&context);
    if (!fitted) continue;
    atlas.width_ = atlas.height_ = side;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const stbtt_packedchar& p = packed[k];
      atlas.glyphs_[points[k]] = {static_cast<float>(p.x0),
                                  static_cast<float>(p.y0),
                                  static_cast<float>(p.x1),
                                  static_cast<float>(p.y1),
                                  p.xoff,
                                  p.yoff,
                                  p.xoff2,
                                  p.yoff2,
                                  p.xadvance};
    }
    return atlas;
  }
  throw std::runtime_error(font_path + ": the glyphs at " + std::to_string(pixel_height) +
                           " px do not fit a 4096 px atlas");
}

GlyphAtlas GlyphAtlas::builtIn(float pixel_height) {
  requirePixelHeight(pixel_height);
  // stb_easy_font's glyphs sit in a 12 px line (7 px capitals from y = 0, descenders below).
  const int scale = std::max(1, static_cast<int>(std::lround(pixel_height / 12.0f)));
  const int cell = 12 * scale, columns = 16;
  GlyphAtlas atlas;
  atlas.pixel_height_ = static_cast<float>(cell);
  atlas.ascent_ = static_cast<float>(8 * scale);
  atlas.line_height_ = static_cast<float>(cell);
  atlas.width_ = atlas.height_ = columns * cell;
  atlas.coverage_.assign(static_cast<std::size_t>(atlas.width_) * static_cast<std::size_t>(atlas.height_), 0);
  std::vector<float> quads(4 * 4 * 256);  // stb_easy_font's vertices: x, y, z and four colour bytes
  for (char32_t c = 0x20; c <= 0x7E; ++c) {
    char text[2] = {static_cast<char>(c), '\0'};
    const int index = static_cast<int>(c - 0x20), cx = (index % columns) * cell, cy = (index / columns) * cell;
    const int count =
        stb_easy_font_print(0, 0, text, nullptr, quads.data(), static_cast<int>(quads.size() * sizeof(float)));
    for (int q = 0; q < count; ++q) {
      const float* v = &quads[static_cast<std::size_t>(q) * 16];  // corners 0 and 2 span the quad
      for (int y = static_cast<int>(v[1]) * scale; y < static_cast<int>(v[9]) * scale; ++y)
        for (int x = static_cast<int>(v[0]) * scale; x < static_cast<int>(v[8]) * scale; ++x)
          if (x < cell && y < cell) atlas.coverage_[static_cast<std::size_t>(cy + y) * atlas.width_ + cx + x] = 255;
    }
    const float advance = static_cast<float>(stb_easy_font_width(text) * scale);
    const float x0 = static_cast<float>(cx), y0 = static_cast<float>(cy), side = static_cast<float>(cell);
    atlas.glyphs_[c] = {x0, y0, x0 + side, y0 + side, 0.0f, -atlas.ascent_, side, side - atlas.ascent_, advance};
  }
  return atlas;
}

const GlyphAtlas::Glyph& GlyphAtlas::glyph(char32_t code_point) const {
  const auto found = glyphs_.find(code_point);
  return found != glyphs_.end() ? found->second : glyphs_.at(U'?');
}

float GlyphAtlas::textWidth(std::string_view text) const {
  float width = 0.0f;
  for (char32_t c : decodeUtf8(text)) width += glyph(c).advance;
  return width;
}

std::vector<std::string> GlyphAtlas::wrap(const std::string& text, float max_width) const {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    // The next word with the spaces before it, so that runs of spaces inside a line survive.
    std::size_t word_start = text.find_first_not_of(' ', start);
    if (word_start == std::string::npos) word_start = text.size();
    std::size_t end = text.find(' ', word_start);
    if (end == std::string::npos) end = text.size();
    const std::string spaced = text.substr(start, end - start), word = text.substr(word_start, end - word_start);
    if (!line.empty() && textWidth(line + spaced) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line += line.empty() ? word : spaced;
    }
    if (end == text.size()) break;
    start = end;
  }
  lines.push_back(line);
  return lines;
}

void GlyphAtlas::layout(std::string_view text, const Eigen::Vector2f& top_left, std::vector<GlyphQuad>& quads) const {
  const Eigen::Vector2f scale(1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_));
  float pen = std::round(top_left.x());
  const float baseline = std::round(top_left.y()) + ascent_;
  for (char32_t c : decodeUtf8(text)) {
    const Glyph& g = glyph(c);
    if (g.x1 > g.x0) {
      quads.push_back(
          {Eigen::Vector2f(pen + g.left, baseline + g.top), Eigen::Vector2f(pen + g.right, baseline + g.bottom),
           Eigen::Vector2f(g.x0, g.y0).cwiseProduct(scale), Eigen::Vector2f(g.x1, g.y1).cwiseProduct(scale)});
    }
    pen += g.advance;
  }
}

}  // namespace kinelab
