// Polynomials in the sines and cosines of joint angles: sorted terms, products, angle sums, text.
#include "trig_polynomial.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "decimal_text.hpp"

namespace kinelab::symbolic {
namespace {

constexpr double kZero = 1e-12;  // a coefficient this small is rounding, not a term

Monomial times(const Monomial& a, const Monomial& b) {
  Monomial out;
  out.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first))
      out.push_back(a[i++]);
    else if (i == a.size() || b[j].first < a[i].first)
      out.push_back(b[j++]);
    else {
      out.push_back({a[i].first, a[i].second + b[j].second});
      ++i;
      ++j;
    }
  }
  return out;
}

/// `m` without one power of `f`; false when `f` is not a factor of exponent 1 in it.
bool without(const Monomial& m, const Factor& f, Monomial& rest) {
  for (std::size_t k = 0; k < m.size(); ++k)
    if (m[k].first == f && m[k].second == 1) {
      rest = m;
      rest.erase(rest.begin() + static_cast<long>(k));
      return true;
    }
  return false;
}

bool isTrig(const Factor& f) { return f.kind == Factor::Kind::Cos || f.kind == Factor::Kind::Sin; }

/// One angle-sum rewrite in `terms`, if any applies; true when one did.
bool rewriteOneAngleSum(std::map<Monomial, double>& terms) {
  using Kind = Factor::Kind;
  for (const auto& [m, c] : terms)
    for (std::size_t x = 0; x < m.size(); ++x)
      for (std::size_t y = x + 1; y < m.size(); ++y) {
        const Factor a = m[x].first, b = m[y].first;
        if (!isTrig(a) || !isTrig(b) || (a.index & b.index) != 0) continue;
        Monomial rest, core;
        if (!without(m, a, rest) || !without(rest, b, core)) continue;
        // cos cos pairs with -sin sin into cos(A+B); sin cos with cos sin into sin(A+B).
        const bool both_cos = a.kind == Kind::Cos && b.kind == Kind::Cos;
        if (!both_cos && a.kind == b.kind) continue;  // sin sin is the partner of a cos cos term
        const Factor pa{a.kind == Kind::Cos ? Kind::Sin : Kind::Cos, a.index};
        const Factor pb{b.kind == Kind::Cos ? Kind::Sin : Kind::Cos, b.index};
        const Monomial partner = times(core, pa < pb ? Monomial{{pa, 1}, {pb, 1}} : Monomial{{pb, 1}, {pa, 1}});
        const auto found = terms.find(partner);
        const double want = both_cos ? -c : c;
        if (found == terms.end() || std::abs(found->second - want) > 1e-9 * std::abs(c)) continue;
        const Factor sum{both_cos ? Kind::Cos : Kind::Sin, a.index | b.index};
        const double k = c;
        const Monomial mine = m;
        terms.erase(found);
        terms.erase(mine);
        const Monomial merged = times(core, {{sum, 1}});
        if (std::abs(terms[merged] += k) < kZero) terms.erase(merged);
        return true;
      }
  return false;
}

std::string factorText(const Factor& f, int exponent, const SymbolNames& names) {
  using Kind = Factor::Kind;
  std::string out;
  if (isTrig(f)) {
    const bool cos = f.kind == Kind::Cos;
    std::string angle;
    for (int j = 0; j < 64; ++j)
      if (f.index >> j & 1u) {
        const std::string& name = names.joints.at(static_cast<std::size_t>(j));
        // "q12" abbreviates to "12": the joints' numbers when they are q1, q2, ...
        angle += names.abbreviate ? (name.size() > 1 && name[0] == 'q' ? name.substr(1) : name)
                                  : (angle.empty() ? "" : "+") + name;
      }
    out = names.abbreviate ? std::string(cos ? "c" : "s") + angle : std::string(cos ? "cos(" : "sin(") + angle + ")";
  } else if (f.kind == Kind::Slide) {
    out = names.joints.at(static_cast<std::size_t>(f.index));
  } else {
    const std::string& name = names.parameters.at(static_cast<std::size_t>(f.index));
    out = f.kind == Kind::Parameter ? name : (f.kind == Kind::ParameterCos ? "cos(" : "sin(") + name + ")";
  }
  return exponent == 1 ? out : out + "^" + std::to_string(exponent);
}

std::string coefficientText(double value) {
  char text[32];
  const auto [end, error] = formatDouble(text, text + sizeof text, value);
  return error == std::errc{} ? std::string(text, end) : std::to_string(value);
}

}  // namespace

Polynomial Polynomial::constant(double value) {
  Polynomial p;
  p.add({}, value);
  return p;
}

Polynomial Polynomial::factor(Factor f) {
  Polynomial p;
  p.add({{f, 1}}, 1.0);
  return p;
}

void Polynomial::add(const Monomial& m, double c) {
  if (std::abs(terms_[m] += c) < kZero) terms_.erase(m);
}

Polynomial& Polynomial::operator+=(const Polynomial& other) {
  for (const auto& [m, c] : other.terms_) add(m, c);
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other) {
  for (const auto& [m, c] : other.terms_) add(m, -c);
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial out;
  for (const auto& [ma, ca] : a.terms_)
    for (const auto& [mb, cb] : b.terms_) out.add(times(ma, mb), ca * cb);
  return out;
}

Polynomial operator*(double k, const Polynomial& p) {
  Polynomial out;
  for (const auto& [m, c] : p.terms_) out.add(m, k * c);
  return out;
}

double Polynomial::evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const {
  using Kind = Factor::Kind;
  double sum = 0.0;
  for (const auto& [m, c] : terms_) {
    double term = c;
    for (const auto& [f, exponent] : m) {
      double value = 0.0;
      if (isTrig(f)) {
        double angle = 0.0;
        for (std::uint64_t bits = f.index; bits != 0; bits &= bits - 1)
          angle += q.at(static_cast<std::size_t>(std::countr_zero(bits)));
        value = f.kind == Kind::Cos ? std::cos(angle) : std::sin(angle);
      } else if (f.kind == Kind::Slide) {
        value = q.at(static_cast<std::size_t>(f.index));
      } else {
        const double p = parameters.at(static_cast<std::size_t>(f.index));
        value = f.kind == Kind::Parameter ? p : (f.kind == Kind::ParameterCos ? std::cos(p) : std::sin(p));
      }
      for (int e = 0; e < exponent; ++e) term *= value;
    }
    sum += term;
  }
  return sum;
}

Polynomial Polynomial::withAngleSums() const {
  Polynomial out = *this;
  while (rewriteOneAngleSum(out.terms_)) {
  }
  return out;
}

std::string text(const Polynomial& p, const SymbolNames& names) {
  if (p.isZero()) return "0";
  std::string out;
  // Terms with more factors first (the constant last): "0.5*cos(q1) + d3 + 0.25".
  std::vector<std::pair<const Monomial*, double>> order;
  for (const auto& [m, c] : p.terms()) order.push_back({&m, c});
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first->size() > b.first->size(); });
  for (const auto& [m, c] : order) {
    const bool negative = c < 0.0;
    out += out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    const double magnitude = std::abs(c);
    std::string factors;
    for (const auto& [f, exponent] : *m) factors += (factors.empty() ? "" : "*") + factorText(f, exponent, names);
    if (factors.empty())
      out += coefficientText(magnitude);
    else if (std::abs(magnitude - 1.0) < kZero)
      out += factors;
    else
      out += coefficientText(magnitude) + "*" + factors;
  }
  return out;
}

}  // namespace kinelab::symbolic
