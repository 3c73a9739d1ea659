// Formula text in two notations, parenthesised by precedence, zeros dropped where they vanish.
#include "formula.hpp"

#include <algorithm>
#include <cmath>

#include "polynomial_text.hpp"

namespace kinelab::symbolic {
namespace {

Formula grouped(const Formula& f, int at_least) {
  if (f.precedence >= at_least) return f;
  return {"(" + f.python + ")", "\\left(" + f.latex + "\\right)", 3};
}

}  // namespace

Formula Formula::number(double value) {
  const std::string written = coefficientText(value);  // as the polynomials write their numbers
  return {written, written, value < 0.0 ? 0 : 3};      // a negative number groups like a difference
}

Formula operator+(const Formula& a, const Formula& b) {
  if (a.isZero()) return b;
  if (b.isZero()) return a;
  if (b.python.starts_with('-') && b.precedence > 0)
    return a - Formula{b.python.substr(1), b.latex.substr(1), b.precedence};
  return {a.python + " + " + b.python, a.latex + " + " + b.latex, 0};
}

Formula operator-(const Formula& a, const Formula& b) {
  if (b.isZero()) return a;
  if (a.isZero()) return -b;
  const Formula right = grouped(b, 1);
  return {a.python + " - " + right.python, a.latex + " - " + right.latex, 0};
}

Formula operator-(const Formula& a) {
  if (a.isZero()) return a;
  const Formula inner = grouped(a, 1);
  return {"-" + inner.python, "-" + inner.latex, 0};
}

Formula operator*(const Formula& a, const Formula& b) {
  const Formula left = grouped(a, 1), right = grouped(b, 2);
  return {left.python + "*" + right.python, left.latex + " \\cdot " + right.latex, 1};
}

Formula operator/(const Formula& a, const Formula& b) {
  const Formula left = grouped(a, 1), right = grouped(b, 2);
  return {left.python + "/" + right.python, "\\frac{" + a.latex + "}{" + b.latex + "}", 1};
}

Formula squared(const Formula& a) {
  const Formula base = grouped(a, 3);
  return {base.python + "**2", base.latex + "^{2}", 2};
}

Formula squareRoot(const Formula& a) { return {"sqrt(" + a.python + ")", "\\sqrt{" + a.latex + "}", 3}; }

Formula atan2(const Formula& y, const Formula& x) {
  return {"atan2(" + y.python + ", " + x.python + ")",
          "\\operatorname{atan2}\\left(" + y.latex + ", " + x.latex + "\\right)", 3};
}

Formula withSign(double sign, const Formula& a) { return sign < 0.0 ? -a : a; }

}  // namespace kinelab::symbolic
