// Polynomials as text, in SymPy's syntax or LaTeX: shared factors taken out of parentheses, the
// robot's numbers as its file writes them, and long results with their repeated sums named.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "trig_polynomial.hpp"

namespace kinelab::symbolic {

/// How text is written: Python (SymPy's syntax: "0.5*cos(q1) + a2*sin(q1+q2)**2", which sympify
/// reads) or LaTeX for KaTeX and amsmath ("0.5\cos q_{1} + a_{2}\sin^{2}(q_{1}+q_{2})").
enum class Notation : std::uint8_t { Python, Latex };

/// The polynomial as text: terms with more factors first, the constant last; what all terms share
/// written once in front ("0.5*(cos(q1) + cos(q1+q2))"), then the factor most terms share taken
/// out of parentheses, again within them ("cos(q6)*(...) - sin(q6)*(...)"), as a matrix product
/// nests them; the robot's numbers as its file gives them (0.4318, not 2159/5000).
std::string text(const Polynomial& p, const SymbolNames& names, Notation notation = Notation::Python);

/// A number as the text writes it: the robot file's numbers as written (0.4318), a product of them
/// to 13 significant digits, so that 0.4318*0.18645 reads 0.080509645432, not 0.08050964543200004.
std::string coefficientText(double value);

/// One factor as text: "sin(q5)", "a1", "d3".
std::string factorText(const Factor& f, const SymbolNames& names, Notation notation = Notation::Python);

/// A robot's name for a variable or parameter ("q1", "alpha2", "shoulder_pan_joint") in LaTeX:
/// q_{1}, \alpha_{2}, \mathrm{shoulder\_pan\_joint}.
std::string latexSymbol(const std::string& name);

/// Entries written with their repeated sums named: each parenthesised sum of at least
/// `min_characters` that occurs twice or more among the entries (or its negative) is written once
/// as u1, u2, ... in `definitions`, in order of first appearance, and by its name in the entries.
struct NamedText {
  std::vector<std::string> entries;
  std::vector<std::pair<std::string, std::string>> definitions;  ///< (u1, its text), ...
};
NamedText textWithNamedSums(const std::vector<Polynomial>& entries, const SymbolNames& names,
                            Notation notation = Notation::Python, std::size_t min_characters = 24);

}  // namespace kinelab::symbolic
