// Each node becomes a Fragment in its own baseline coordinates (x from its left edge, y down from
// its baseline); a parent places its children's fragments by offsetting them into its own.
#include "math_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinelab::typeset {
namespace {

constexpr float kPi = 3.14159265f;
constexpr float kScriptScale = 0.7f;     ///< a script's size over its base's
constexpr float kFractionScale = 0.85f;  ///< a fraction's parts over the surrounding size
constexpr float kMinScale = 0.5f;        ///< of the formula's size: nothing shrinks below this
constexpr float kAxis = 0.25f;           ///< the maths axis (fraction bars, matrix centres) above the baseline, em

struct Fragment {
  float width = 0, ascent = 0, descent = 0;
  MathPicture content;  ///< y relative to the baseline (negative above it)

  void place(const Fragment& child, float dx, float dy) {
    for (GlyphRun g : child.content.glyphs) {
      g.top_left = {g.top_left.x + dx, g.top_left.y + dy};
      g.baseline += dy;
      content.glyphs.push_back(std::move(g));
    }
    for (Box b : child.content.rules) content.rules.push_back({b.x0 + dx, b.y0 + dy, b.x1 + dx, b.y1 + dy});
    for (Stroke s : child.content.strokes) {
      for (Point& p : s.points) p = {p.x + dx, p.y + dy};
      content.strokes.push_back(std::move(s));
    }
    for (IndexedSymbol s : child.content.symbols) {
      s.box = {s.box.x0 + dx, s.box.y0 + dy, s.box.x1 + dx, s.box.y1 + dy};
      content.symbols.push_back(std::move(s));
    }
  }
  /// Grows the vertical extent to hold `child` placed `dy` below this baseline.
  void cover(const Fragment& child, float dy) {
    ascent = std::max(ascent, child.ascent - dy);
    descent = std::max(descent, child.descent + dy);
  }
};

/// TeX's atom classes, which decide the space between neighbours.
enum class AtomClass { Ord, Op, Bin, Rel, Open, Close, Punct, Inner, Space };

bool isRelation(const std::string& sign) {
  return sign == "=" || sign == "<" || sign == ">" || sign == "≤" || sign == "≥" || sign == "→";
}

AtomClass classOf(const Node& n) {
  switch (n.kind) {
    case NodeKind::Function: return AtomClass::Op;
    case NodeKind::Operator: return isRelation(n.text) ? AtomClass::Rel : AtomClass::Bin;
    case NodeKind::Punct: return AtomClass::Punct;
    case NodeKind::Open: return AtomClass::Open;
    case NodeKind::Close: return AtomClass::Close;
    case NodeKind::Fenced: return AtomClass::Inner;
    case NodeKind::Space: return AtomClass::Space;
    case NodeKind::Scripts: return classOf(n.children[0]);
    default: return AtomClass::Ord;
  }
}

/// The space between a left and a right neighbour, in eighteenths of an em (TeX's mu).
float spaceMu(AtomClass left, AtomClass right) {
  using A = AtomClass;
  if (left == A::Space || right == A::Space) return 0;
  if (left == A::Bin || right == A::Bin) return 4;
  if (left == A::Rel || right == A::Rel) return left == right ? 0 : 5;
  if (left == A::Punct) return 3;
  if (left == A::Op) return right == A::Ord ? 3 : 0;  // cos q, but cos(q) and atan2(y, x)
  if (right == A::Op) return left == A::Open ? 0 : 3;
  if (left == A::Inner || right == A::Inner) return left == A::Open || right == A::Close ? 0 : 3;
  return 0;
}

class Layout {
 public:
  Layout(const FontMetrics& font, float size_px) : font_(font), min_px_(size_px * kMinScale) {}

  Fragment of(const Node& n, float px) {
    switch (n.kind) {
      case NodeKind::Row: return row(n.children, px);
      case NodeKind::Scripts: return scripts(n, px);
      case NodeKind::Fraction: return fraction(n, px);
      case NodeKind::Root: return root(of(n.children[0], px), px);
      case NodeKind::Accent: return accent(of(n.children[0], px), px, isShortLetter(n.children[0]));
      case NodeKind::Fenced: return fenced(n, px);
      case NodeKind::Matrix:
      case NodeKind::Aligned: return grid(n, px);
      case NodeKind::Space: {
        Fragment f;
        f.width = n.width_em * px;
        return f;
      }
      default: return text(n.text, px);
    }
  }

 private:
  float smaller(float px, float scale) const { return std::max(px * scale, min_px_); }

  Fragment text(const std::string& s, float px) const {
    Fragment f;
    f.width = font_.advance(s) * px;
    f.ascent = font_.ascent * px;
    f.descent = font_.descent * px;
    f.content.glyphs.push_back({{0.0f, -f.ascent}, 0.0f, px, s});
    return f;
  }

  /// `items` side by side; `after_ord` as if an ordinary atom came first (aligned's right-hand
  /// columns, which begin with the = that the left-hand column's last atom stands before).
  Fragment row(const std::vector<Node>& items, float px, bool after_ord = false) {
    Fragment f;
    f.ascent = font_.ascent * px * 0.5f;  // an empty row still has a line's middle
    AtomClass previous = after_ord ? AtomClass::Ord : AtomClass::Open;
    bool first = !after_ord;
    for (const Node& item : items) {
      AtomClass c = classOf(item);
      // A binary sign with nothing to its left is unary: −sin q, (−1).
      if (c == AtomClass::Bin &&
          (first || previous == AtomClass::Bin || previous == AtomClass::Rel || previous == AtomClass::Open ||
           previous == AtomClass::Punct || previous == AtomClass::Op))
        c = AtomClass::Ord;
      if (!first) f.width += spaceMu(previous, c) / 18.0f * px;
      const Fragment child = of(item, px);
      f.place(child, f.width, 0.0f);
      f.cover(child, 0.0f);
      f.width += child.width;
      previous = c;
      first = false;
    }
    return f;
  }

  /// The plain text of a script made of letters and digits only ("1", "23"), else empty.
  static std::string indexText(const Node& script) {
    if (script.kind == NodeKind::Number || script.kind == NodeKind::Symbol) return script.text;
    if (script.kind != NodeKind::Row) return {};
    std::string out;
    for (const Node& c : script.children) {
      if (c.kind != NodeKind::Number && c.kind != NodeKind::Symbol) return {};
      out += c.text;
    }
    return out;
  }

  Fragment scripts(const Node& n, float px) {
    const Node& base_node = n.children[0];
    Fragment base = of(base_node, px);
    const float script_px = smaller(px, kScriptScale);
    Fragment f = base;
    float script_width = 0;
    if (!n.children[1].empty()) {
      const Fragment sub = of(n.children[1], script_px);
      const float dy = std::max(0.22f * px, sub.ascent - 0.45f * px);
      f.place(sub, base.width, dy);
      f.cover(sub, dy);
      script_width = sub.width;
    }
    if (!n.children[2].empty()) {
      const Fragment sup = of(n.children[2], script_px);
      const float dy = -std::max(0.38f * px, base.ascent - 0.55f * sup.ascent);
      f.place(sup, base.width, dy);
      f.cover(sup, dy);
      script_width = std::max(script_width, sup.width);
    }
    f.width = base.width + script_width + 0.05f * px;
    const std::string sub = indexText(n.children[1]), sup = indexText(n.children[2]);
    if ((base_node.kind == NodeKind::Symbol || base_node.kind == NodeKind::Text) && (!sub.empty() || !sup.empty()))
      f.content.symbols.push_back({{0.0f, -f.ascent, f.width, f.descent}, base_node.text, sub, sup});
    return f;
  }

  Fragment fraction(const Node& n, float px) {
    const float part_px = smaller(px, kFractionScale);
    const Fragment num = of(n.children[0], part_px), den = of(n.children[1], part_px);
    const float axis = kAxis * px, bar = std::max(1.0f, 0.05f * px), gap = 0.15f * px, pad = 0.1f * px;
    Fragment f;
    f.width = std::max(num.width, den.width) + 2 * pad;
    const float num_dy = -axis - bar / 2 - gap - num.descent, den_dy = -axis + bar / 2 + gap + den.ascent;
    f.place(num, (f.width - num.width) / 2, num_dy);
    f.place(den, (f.width - den.width) / 2, den_dy);
    f.cover(num, num_dy);
    f.cover(den, den_dy);
    f.content.rules.push_back({pad / 2, -axis - bar / 2, f.width - pad / 2, -axis + bar / 2});
    return f;
  }

  Fragment root(const Fragment& radicand, float px) const {
    const float stroke = std::max(1.0f, 0.06f * px), top = -radicand.ascent - 0.12f * px,
                bottom = radicand.descent + 0.05f * px, sign = 0.55f * px;
    Fragment f;
    f.place(radicand, sign + 0.05f * px, 0.0f);
    f.width = sign + radicand.width + 0.15f * px;
    f.ascent = -top + stroke;
    f.descent = bottom + stroke / 2;
    const float mid = -kAxis * px;
    f.content.strokes.push_back({{{0.0f, mid + 0.05f * px},
                                  {0.15f * sign, mid - 0.05f * px},
                                  {0.45f * sign, bottom},
                                  {sign, top},
                                  {f.width, top}},
                                 stroke});
    return f;
  }

  /// A letter without an ascender (q, φ's stem aside): an accent sits at its x-height, not over
  /// the line's ascent.
  static bool isShortLetter(const Node& n) {
    static const std::string kShort = "acegmnopqrsuvwxyz";
    return n.kind == NodeKind::Symbol && n.text.size() == 1 && kShort.find(n.text[0]) != std::string::npos;
  }

  Fragment accent(const Fragment& base, float px, bool short_letter) const {
    Fragment f = base;
    const float top = short_letter ? 0.56f * px : base.ascent;
    const float dot = std::max(2.0f, 0.12f * px), x = base.width / 2, y = -top - 0.1f * px;
    f.content.rules.push_back({x - dot / 2, y - dot, x + dot / 2, y});
    f.ascent = std::max(base.ascent, top + 0.1f * px + dot);
    return f;
  }

  /// A delimiter ( ) [ ] | from `top` to `bottom` in a box `width` wide at x = 0, as a stroke.
  static Stroke delimiterStroke(char d, float width, float top, float bottom, float stroke) {
    Stroke s{{}, stroke};
    const float in = width * 0.75f, out = width * 0.2f;
    switch (d) {
      case '[': s.points = {{in, top}, {out, top}, {out, bottom}, {in, bottom}}; break;
      case ']': s.points = {{width - in, top}, {width - out, top}, {width - out, bottom}, {width - in, bottom}}; break;
      case '|': s.points = {{width / 2, top}, {width / 2, bottom}}; break;
      default: {  // ( or ): half an ellipse
        const bool left = d == '(';
        for (int k = 0; k <= 16; ++k) {
          const float t = static_cast<float>(k) / 16.0f, bulge = std::sin(kPi * t) * (in - out);
          s.points.push_back({left ? in - bulge : width - in + bulge, top + t * (bottom - top)});
        }
      }
    }
    return s;
  }

  /// `content` between delimiters grown to its height (glyphs where a line's height holds it).
  Fragment delimited(const Fragment& content, char left, char right, float px, float inner_pad) const {
    const float axis = kAxis * px;
    // Glyphs for a line with scripts in it (q₁); grown strokes only for fractions and matrices.
    const bool one_line = content.ascent <= font_.ascent * px * 1.15f && content.descent <= font_.descent * px * 1.8f;
    Fragment f;
    const auto put = [&](char d) {
      if (d == '.' || d == '\0') return;
      if (one_line) {
        const Fragment glyph = text(std::string(1, d), px);
        f.place(glyph, f.width, 0.0f);
        f.cover(glyph, 0.0f);
        f.width += glyph.width;
        return;
      }
      const float half = std::max(content.ascent - axis, content.descent + axis) + 0.1f * px, width = 0.4f * px;
      Stroke s = delimiterStroke(d, width, -axis - half, -axis + half, std::max(1.0f, 0.07f * px));
      for (Point& p : s.points) p.x += f.width;
      f.content.strokes.push_back(std::move(s));
      f.ascent = std::max(f.ascent, axis + half);
      f.descent = std::max(f.descent, half - axis);
      f.width += width;
    };
    put(left);
    f.width += inner_pad;
    f.place(content, f.width, 0.0f);
    f.cover(content, 0.0f);
    f.width += content.width + inner_pad;
    put(right);
    return f;
  }

  Fragment fenced(const Node& n, float px) { return delimited(of(n.children[0], px), n.text[0], n.text[1], px, 0.0f); }

  /// A matrix, or aligned's columns (right, left, right, ... with the pairs 2 em apart).
  Fragment grid(const Node& n, float px) {
    const bool aligned = n.kind == NodeKind::Aligned;
    std::vector<std::vector<Fragment>> cells;
    std::size_t columns = 0;
    for (const auto& row : n.cells) {
      cells.emplace_back();
      for (std::size_t c = 0; c < row.size(); ++c)
        cells.back().push_back(aligned && c % 2 == 1 ? this->row(row[c].children, px, true) : of(row[c], px));
      columns = std::max(columns, row.size());
    }
    std::vector<float> width(columns, 0.0f);
    for (const auto& row : cells)
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].width);
    // Each column's left edge: matrix columns 1 em apart, aligned's pairs 2 em apart.
    std::vector<float> left(columns, 0.0f);
    for (std::size_t c = 1; c < columns; ++c)
      left[c] = left[c - 1] + width[c - 1] + (aligned ? (c % 2 == 0 ? 2.0f * px : 0.0f) : 1.0f * px);
    const float row_gap = (aligned ? 0.3f : 0.35f) * px;
    float height = 0;
    for (const auto& row : cells) {
      float ascent = font_.ascent * px, descent = font_.descent * px;
      for (const Fragment& c : row) ascent = std::max(ascent, c.ascent), descent = std::max(descent, c.descent);
      height += ascent + descent;
    }
    height += row_gap * static_cast<float>(cells.size() > 0 ? cells.size() - 1 : 0);
    Fragment body;
    float y = -kAxis * px - height / 2;
    for (const auto& row : cells) {
      float ascent = font_.ascent * px, descent = font_.descent * px;
      for (const Fragment& c : row) ascent = std::max(ascent, c.ascent), descent = std::max(descent, c.descent);
      for (std::size_t c = 0; c < row.size(); ++c) {
        const float slack = width[c] - row[c].width;
        const float dx = aligned ? (c % 2 == 0 ? slack : 0.0f) : slack / 2;
        body.place(row[c], left[c] + dx, y + ascent);
      }
      y += ascent + descent + row_gap;
    }
    body.width = columns ? left.back() + width.back() : 0.0f;
    body.ascent = kAxis * px + height / 2;
    body.descent = height / 2 - kAxis * px;
    if (aligned || n.text.empty()) return body;
    return delimited(body, n.text[0], n.text[1], px, 0.2f * px);
  }

  const FontMetrics& font_;
  float min_px_;
};

}  // namespace

MathPicture layoutMath(const Node& formula, const FontMetrics& font, float size_px) {
  if (!font.advance) throw std::invalid_argument("layoutMath: the font metrics have no advance function");
  if (!(size_px > 0.0f && size_px < 1000.0f))
    throw std::invalid_argument("layoutMath: a size of " + std::to_string(size_px) + " px");
  Layout layout(font, size_px);
  const Fragment f = layout.of(formula, size_px);
  Fragment page;
  page.place(f, 0.0f, f.ascent);
  MathPicture picture = std::move(page.content);
  picture.width = std::max(f.width, 0.0f);  // negative spaces (\!) can pull a row left of its start
  picture.height = f.ascent + f.descent;
  picture.baseline = f.ascent;
  return picture;
}

}  // namespace kinelab::typeset
