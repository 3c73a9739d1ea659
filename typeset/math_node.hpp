// A formula as a tree of TeX's atoms, as math_reader makes it from LaTeX and math_layout lays it
// out: symbols, numbers, operators, function names, text, and the constructions (scripts,
// fractions, roots, fences, matrices, accents) over rows of them.
#pragma once

#include <string>
#include <vector>

namespace kinelab::typeset {

enum class NodeKind {
  Symbol,    ///< a variable or constant in one letter (q, θ, φ): `text`
  Number,    ///< digits and a decimal point: `text`
  Operator,  ///< a binary operator (+ − × ·) or relation (= ≤): `text`, spaced by its OperatorClass
  Punct,     ///< , ; : — a thin space after
  Open,      ///< ( [ — no space inside
  Close,     ///< ) ]
  Function,  ///< sin, cos, atan2, det: upright, a thin space before an operand that is not fenced
  Text,      ///< \text{...} and \mathrm{...}: upright, spaces kept
  Space,     ///< an explicit space (\, \; \quad): `width_em`
  Row,       ///< children side by side
  Scripts,   ///< children[0] the base, children[1] the subscript, children[2] the superscript (empty rows when absent)
  Fraction,  ///< children[0] over children[1]
  Root,      ///< the square root of children[0]
  Accent,    ///< children[0] with a dot above (\dot)
  Fenced,    ///< children[0] between the delimiters `text` (two code points, '.' for none), grown to its height
  Matrix,    ///< `cells`, row by row, between the delimiters `text` ("[]", "()", or "" for none)
  Aligned,   ///< `cells` as amsmath's aligned: columns alternately right and left aligned, no delimiters
};

struct Node {
  NodeKind kind = NodeKind::Row;
  std::string text;  ///< UTF-8
  float width_em = 0.0f;
  std::vector<Node> children;
  std::vector<std::vector<Node>> cells;  ///< each cell a Row

  bool empty() const { return kind == NodeKind::Row && children.empty(); }
};

}  // namespace kinelab::typeset
