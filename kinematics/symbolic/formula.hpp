// Formulas that are not polynomials (the closed-form IK's sqrt and atan2), built once and written
// twice: in SymPy's syntax and in LaTeX, with the parentheses their precedence needs.
#pragma once

#include <memory>
#include <string>

namespace kinelab::symbolic {

struct Formula {
  std::string python, latex;
  int precedence = 3;  ///< 0 a sum, 1 a product or quotient, 2 a power, 3 an atom or a call
  /// For -f: f, so that signs cancel (-(-f) = f, a + (-f) = a - f, (-f) g = -(f g)); else null.
  std::shared_ptr<const Formula> negation_of;

  static Formula number(double value);
  /// A symbol named `python` in SymPy and `latex` in LaTeX ("px", "p_{x}").
  static Formula symbol(const std::string& python, const std::string& latex) { return {python, latex, 3, nullptr}; }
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
Formula arccos(const Formula& x);
Formula cosine(const Formula& angle);
Formula sine(const Formula& angle);
/// A sign symbol (+1 or -1) times a: written without the product's dot in LaTeX (\sigma \sqrt{x}).
Formula signTimes(const Formula& sign, const Formula& a);
/// sign * a for sign +-1: a itself or -a.
Formula withSign(double sign, const Formula& a);

}  // namespace kinelab::symbolic
