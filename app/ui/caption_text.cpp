// A caption's flow: words and formulas placed left to right, a new line where the next would pass
// the width or the text says so; each line's pieces sit on the line's baseline.
#include "caption_text.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>

#include "lesson_file.hpp"
#include "math_layout.hpp"
#include "math_painter.hpp"
#include "math_reader.hpp"

namespace kinelab {
namespace {

/// A piece before it is placed: its size and how far its top lies above the baseline.
struct Token {
  LaidCaption::Piece piece;
  float width = 0, ascent = 0, descent = 0;
  bool line_break = false;
  bool space_before = false;
};

/// The words of `text` as tokens, each with the space before it noted; newlines as breaks.
void addWords(const std::string& text, ImFont* font, std::vector<Token>& out) {
  std::size_t at = 0;
  bool space = false;
  while (at < text.size()) {
    const char c = text[at];
    if (c == '\n') {
      out.push_back({{}, 0, 0, 0, true, false});
      space = false;
      ++at;
    } else if (c == ' ' || c == '\t') {
      space = true;
      ++at;
    } else {
      const std::size_t end = text.find_first_of(" \t\n", at);
      const std::string word = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
      const float w = font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, word.c_str()).x;
      out.push_back({{0, 0, word, std::nullopt}, w, font->Ascent, -font->Descent, false, space});
      space = false;
      at = end == std::string::npos ? text.size() : end;
    }
  }
}

/// One formula as a token; one that does not read is its source, as text.
Token mathToken(const std::string& latex, ImFont* font, bool space_before) {
  try {
    typeset::MathPicture picture =
        typeset::layoutMath(typeset::readMath(latex), imguiMathMetrics(font), font->FontSize);
    const float width = picture.width, ascent = picture.baseline, descent = picture.height - picture.baseline;
    return {{0, 0, "", std::move(picture)}, width, ascent, descent, false, space_before};
  } catch (const std::exception&) {
    const std::string text = "$" + latex + "$";
    const float w = font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, text.c_str()).x;
    return {{0, 0, text, std::nullopt}, w, font->Ascent, -font->Descent, false, space_before};
  }
}

std::vector<Token> tokens(const std::string& caption, ImFont* font) {
  std::vector<CaptionPart> parts;
  try {
    parts = captionParts(caption);
  } catch (const std::invalid_argument&) {
    parts = {{caption, false}};  // an unclosed $: the text as it is
  }
  std::vector<Token> out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (!parts[k].math) {
      addWords(parts[k].text, font, out);
      continue;
    }
    const bool space = k > 0 && !parts[k - 1].math && !parts[k - 1].text.empty() &&
                       (parts[k - 1].text.back() == ' ' || parts[k - 1].text.back() == '\n');
    out.push_back(mathToken(parts[k].text, font, space));
  }
  return out;
}

}  // namespace

LaidCaption layCaption(const std::string& caption, ImFont* font, float width) {
  LaidCaption laid;
  const float space = font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, " ").x;
  std::vector<Token> line;
  float x = 0, y = 0;
  auto finish = [&] {  // the line's pieces on its baseline, the next line under its lowest
    float ascent = font->Ascent, descent = -font->Descent;
    for (const Token& t : line) ascent = std::max(ascent, t.ascent), descent = std::max(descent, t.descent);
    for (Token& t : line) {
      t.piece.y = y + ascent - t.ascent;
      laid.pieces.push_back(std::move(t.piece));
    }
    laid.width = std::max(laid.width, x);
    y += ascent + descent + 0.15f * font->FontSize;
    line.clear();
    x = 0;
  };
  for (Token& t : tokens(caption, font)) {
    if (t.line_break) {
      finish();
      continue;
    }
    const float gap = line.empty() || !t.space_before ? 0.0f : space;
    // A line breaks at a space only: "$q_2$:" keeps its colon, though it may pass the width a little.
    if (!line.empty() && t.space_before && x + gap + t.width > width) finish();
    t.piece.x = x + (line.empty() ? 0.0f : gap);
    x = t.piece.x + t.width;
    line.push_back(std::move(t));
  }
  if (!line.empty()) finish();
  laid.height = y;
  laid.source = caption;
  laid.px = font->FontSize;
  laid.wrap = width;
  return laid;
}

void paintCaption(ImDrawList& draw, const LaidCaption& caption, float x, float y, ImFont* font, unsigned ink) {
  for (const LaidCaption::Piece& p : caption.pieces) {
    const ImVec2 at(x + p.x, y + p.y);
    if (p.math)
      paintMath(draw, *p.math, at, font, ink);
    else
      draw.AddText(font, font->FontSize, at, ink, p.text.c_str());
  }
}

}  // namespace kinelab
