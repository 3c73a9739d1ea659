// Formulas that are not polynomials (the closed-form IK's sqrt and atan2), built once and written
// twice: in SymPy's syntax and in LaTeX, with the parentheses their precedence needs.
#pragma once

#include <string>

namespace kinelab::symbolic {

struct Formula {
  std::string python, latex;
  int precedence = 3;  ///< 0 a sum, 1 a product or quotient, 2 a power, 3 an atom or a call

  static Formula number(double value);
  /// A symbol named `python` in SymPy and `latex` in LaTeX ("px", "p_{x}").
  static Formula symbol(const std::string& python, const std::string& latex) { return {python, latex, 3}; }
  bool isZero() const { return python == "0"; }
};

Formula operator+(const Formula& a, const Formula& b);
Formula operator-(const Formula& a, const Formula& b);
Formula operator-(const Formula& a);
Formula operator*(const Formula& a, const Formula& b);
Formula operator/(const Formula& a, const Formula& b);
Formula squared(const Formula& a);
Formula squareRoot(const Formula& a);
Formula atan2(const Formula& y, const Formula& x);
/// sign * a for sign +-1: a itself or -a.
Formula withSign(double sign, const Formula& a);

}  // namespace kinelab::symbolic
