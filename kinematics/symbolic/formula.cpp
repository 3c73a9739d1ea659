// Formula text in two notations, parenthesised by precedence, zeros dropped where they vanish.
#include "formula.hpp"

#include <algorithm>
#include <cmath>

#include "polynomial_text.hpp"

namespace kinelab::symbolic {
namespace {

Formula grouped(const Formula& f, int at_least) {
  if (f.precedence >= at_least) return f;
  return {"(" + f.python + ")", "\\left(" + f.latex + "\\right)", 3, nullptr};
}

/// "-f" for a formula f that is not itself a negation.
Formula negated(const Formula& f) {
  const Formula inner = grouped(f, 1);
  return {"-" + inner.python, "-" + inner.latex, 0, std::make_shared<const Formula>(f)};
}

}  // namespace

Formula Formula::number(double value) {
  if (value < 0.0) return negated(number(-value));     // a negative number groups like a difference
  const std::string written = coefficientText(value);  // as the polynomials write their numbers
  return {written, written, 3, nullptr};
}

Formula operator+(const Formula& a, const Formula& b) {
  if (a.isZero()) return b;
  if (b.isZero()) return a;
  if (b.negation_of) return a - *b.negation_of;
  return {a.python + " + " + b.python, a.latex + " + " + b.latex, 0, nullptr};
}

Formula operator-(const Formula& a, const Formula& b) {
  if (b.isZero()) return a;
  if (a.isZero()) return -b;
  if (b.negation_of) return a + *b.negation_of;
  const Formula right = grouped(b, 1);
  return {a.python + " - " + right.python, a.latex + " - " + right.latex, 0, nullptr};
}

Formula operator-(const Formula& a) {
  if (a.isZero()) return a;
  if (a.negation_of) return *a.negation_of;
  return negated(a);
}

Formula operator*(const Formula& a, const Formula& b) {
  if (a.negation_of) return -(*a.negation_of * b);
  if (b.negation_of) return -(a * *b.negation_of);
  const Formula left = grouped(a, 1), right = grouped(b, 2);
  return {left.python + "*" + right.python, left.latex + " \\cdot " + right.latex, 1, nullptr};
}

Formula operator/(const Formula& a, const Formula& b) {
  if (a.negation_of) return -(*a.negation_of / b);
  const Formula left = grouped(a, 1), right = grouped(b, 2);
  return {left.python + "/" + right.python, "\\frac{" + a.latex + "}{" + b.latex + "}", 1, nullptr};
}

Formula squared(const Formula& a) {
  if (a.negation_of) return squared(*a.negation_of);
  const Formula base = grouped(a, 3);
  return {base.python + "**2", base.latex + "^{2}", 2, nullptr};
}

Formula squareRoot(const Formula& a) { return {"sqrt(" + a.python + ")", "\\sqrt{" + a.latex + "}", 3, nullptr}; }

Formula atan2(const Formula& y, const Formula& x) {
  return {"atan2(" + y.python + ", " + x.python + ")",
          "\\operatorname{atan2}\\left(" + y.latex + ", " + x.latex + "\\right)", 3, nullptr};
}

Formula arccos(const Formula& x) {
  return {"acos(" + x.python + ")", "\\arccos\\left(" + x.latex + "\\right)", 3, nullptr};
}

Formula cosine(const Formula& angle) {
  return {"cos(" + angle.python + ")", "\\cos\\left(" + angle.latex + "\\right)", 3, nullptr};
}

Formula sine(const Formula& angle) {
  return {"sin(" + angle.python + ")", "\\sin\\left(" + angle.latex + "\\right)", 3, nullptr};
}

Formula signTimes(const Formula& sign, const Formula& a) {
  const Formula right = grouped(a, 2);
  return {sign.python + "*" + right.python, sign.latex + " " + right.latex, 1, nullptr};
}

Formula withSign(double sign, const Formula& a) { return sign < 0.0 ? -a : a; }

}  // namespace kinelab::symbolic
