// LaTeX math, the subset Kinelab writes and a lesson's captions use, read into a Node tree:
// letters, numbers, operators, _ and ^, braces, the commands of math_symbols, \frac, \sqrt, \dot,
// \text, \mathrm, \operatorname, \left...\right, and the bmatrix, pmatrix, matrix and aligned
// environments with & and \\.
#pragma once

#include <stdexcept>
#include <string_view>

#include "math_node.hpp"

namespace kinelab::typeset {

/// What the reader refuses, with the column (1-based, in bytes) where it saw it:
/// "column 7: unknown command \foo".
struct MathSyntaxError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Formulas longer than this are refused: a reader of the panel cannot read them anyway, and the
/// layout's size stays bounded.
inline constexpr std::size_t kMaxMathBytes = 200000;
/// Groups nested deeper than this are refused (the reader recurses once per level: a group, a
/// script, a root or an accent).
inline constexpr int kMaxMathDepth = 64;
/// A matrix or aligned block of more cells is refused (a Jacobian of 64 joints has 384).
inline constexpr std::size_t kMaxMatrixCells = 4096;

/// The tree of `latex` (a Row). Throws MathSyntaxError.
Node readMath(std::string_view latex);

}  // namespace kinelab::typeset
