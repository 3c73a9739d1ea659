// Polynomials in the sines and cosines of angle sums: sorted terms, products, angle sums.
#include "trig_polynomial.hpp"

#include "cancel_scope.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace kinelab::symbolic {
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

/// `m` without `power` powers of `f`; false when `f` has fewer in it.
bool without(const Monomial& m, const Factor& f, int power, Monomial& rest) {
  for (std::size_t k = 0; k < m.size(); ++k)
    if (m[k].first == f && m[k].second >= power) {
      rest = m;
      if ((rest[k].second -= power) == 0) rest.erase(rest.begin() + static_cast<long>(k));
      return true;
    }
  return false;
}

namespace {

bool disjoint(const Factor& a, const Factor& b) {
  return (a.joints & b.joints) == 0 && (a.parameters & b.parameters) == 0;
}

Factor partnerOf(const Factor& f) {
  return f.kind == Factor::Kind::Cos ? Factor::sin(f.joints, f.parameters) : Factor::cos(f.joints, f.parameters);
}

/// One angle-sum rewrite in `terms`, if any applies; true when one did.
bool rewriteOneAngleSum(std::map<Monomial, double>& terms) {
  using Kind = Factor::Kind;
  for (const auto& [m, c] : terms)
    for (std::size_t x = 0; x < m.size(); ++x)
      for (std::size_t y = x + 1; y < m.size(); ++y) {
        const Factor a = m[x].first, b = m[y].first;
        if (!a.isTrig() || !b.isTrig() || !disjoint(a, b)) continue;
        Monomial rest, core;
        if (!without(m, a, 1, rest) || !without(rest, b, 1, core)) continue;
        // cos cos pairs with -sin sin into cos(A+B); sin cos with cos sin into sin(A+B).
        const bool both_cos = a.kind == Kind::Cos && b.kind == Kind::Cos;
        if (!both_cos && a.kind == b.kind) continue;  // sin sin is the partner of a cos cos term
        const Factor pa = partnerOf(a), pb = partnerOf(b);
        const Monomial partner = times(core, pa < pb ? Monomial{{pa, 1}, {pb, 1}} : Monomial{{pb, 1}, {pa, 1}});
        const auto found = terms.find(partner);
        const double want = both_cos ? -c : c;
        if (found == terms.end() || std::abs(found->second - want) > 1e-9 * std::abs(c)) continue;
        const std::uint64_t joints = a.joints | b.joints, parameters = a.parameters | b.parameters;
        const Factor sum = both_cos ? Factor::cos(joints, parameters) : Factor::sin(joints, parameters);
        const double k = c;
        const Monomial mine = m;
        terms.erase(found);
        terms.erase(mine);
        const Monomial merged = times(core, {{sum, 1}});
        if (std::abs(terms[merged] += k) < kZeroCoefficient) terms.erase(merged);
        return true;
      }
  return false;
}

}  // namespace

Polynomial Polynomial::constant(double value) {
  Polynomial p;
  p.add({}, value);
  return p;
}

Polynomial Polynomial::term(const Monomial& m) {
  Polynomial p;
  p.add(m, 1.0);
  return p;
}

Polynomial Polynomial::factor(Factor f) {
  Polynomial p;
  p.add({{f, 1}}, 1.0);
  return p;
}

bool Polynomial::isConstant(double* value) const {
  if (terms_.size() > 1 || (terms_.size() == 1 && !terms_.begin()->first.empty())) return false;
  if (value) *value = terms_.empty() ? 0.0 : terms_.begin()->second;
  return true;
}

void Polynomial::add(const Monomial& m, double c) {
  if (std::abs(terms_[m] += c) < kZeroCoefficient) terms_.erase(m);
}

void Polynomial::addReduced(Monomial m, double c) {
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Factor f = m[k].first;
    if (f.kind != Factor::Kind::Sin || m[k].second < 2) continue;
    // sin^2 x = 1 - cos^2 x
    if ((m[k].second -= 2) == 0) m.erase(m.begin() + static_cast<long>(k));
    addReduced(times(m, {{partnerOf(f), 2}}), -c);
    addReduced(std::move(m), c);
    return;
  }
  add(m, c);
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
  for (const auto& [ma, ca] : a.terms_) {
    pollCancel();  // a large product takes seconds (the Panda with every parameter kept)
    for (const auto& [mb, cb] : b.terms_) out.addReduced(times(ma, mb), ca * cb);
  }
  return out;
}

Polynomial operator*(double k, const Polynomial& p) {
  Polynomial out;
  for (const auto& [m, c] : p.terms_) out.add(m, k * c);
  return out;
}

double Polynomial::evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const {
  auto sum = [](std::uint64_t bits, const std::vector<double>& values) {
    double angle = 0.0;
    for (; bits != 0; bits &= bits - 1) angle += values.at(static_cast<std::size_t>(std::countr_zero(bits)));
    return angle;
  };
  double total = 0.0;
  for (const auto& [m, c] : terms_) {
    double term = c;
    for (const auto& [f, exponent] : m) {
      double value = 0.0;
      if (f.isTrig()) {
        const double angle = sum(f.joints, q) + sum(f.parameters, parameters);
        value = f.kind == Factor::Kind::Cos ? std::cos(angle) : std::sin(angle);
      } else {
        value = f.kind == Factor::Kind::Slide ? q.at(static_cast<std::size_t>(f.index))
                                              : parameters.at(static_cast<std::size_t>(f.index));
      }
      for (int e = 0; e < exponent; ++e) term *= value;
    }
    total += term;
  }
  return total;
}

Polynomial Polynomial::withAngleSums() const {
  Polynomial out = *this;
  while (rewriteOneAngleSum(out.terms_)) pollCancel();
  return out;
}

void checkProductSize(const Polynomial& a, const Polynomial& b, const std::string& what) {
  const std::size_t products = a.terms().size() * b.terms().size();  // each below 2^32 in practice
  if (products > kMaxTermProducts)
    throw std::length_error(what + " would multiply " + std::to_string(a.terms().size()) + " by " +
                            std::to_string(b.terms().size()) +
                            " terms, too many to read or to wait for; keep fewer parameters as symbols");
}

CommonFactor commonFactor(const Polynomial& p) {
  CommonFactor out;
  if (p.isZero()) return out;
  out.factors = p.terms().begin()->first;
  double magnitude = std::abs(p.terms().begin()->second);
  bool all_negative = true, same_magnitude = true;
  for (const auto& [m, c] : p.terms()) {
    Monomial shared;
    for (const auto& [f, exponent] : out.factors)
      for (const auto& [g, other] : m)
        if (f == g) shared.push_back({f, std::min(exponent, other)});
    out.factors = shared;
    all_negative = all_negative && c < 0.0;
    same_magnitude = same_magnitude && std::abs(std::abs(c) - magnitude) <= 1e-12 * magnitude;
  }
  out.coefficient = (same_magnitude ? magnitude : 1.0) * (all_negative ? -1.0 : 1.0);
  for (const auto& [m, c] : p.terms()) {
    Monomial rest = m;
    for (const auto& [f, exponent] : out.factors) {
      Monomial fewer;
      without(rest, f, exponent, fewer);
      rest = std::move(fewer);
    }
    out.rest.add(rest, c / out.coefficient);
  }
  return out;
}

bool divideByTerm(const Polynomial& p, const Monomial& m, double c, Polynomial& quotient) {
  Polynomial out;
  for (const auto& [term, k] : p.terms()) {
    Monomial rest = term;
    for (const auto& [f, exponent] : m) {
      Monomial fewer;
      if (!without(rest, f, exponent, fewer)) return false;
      rest = std::move(fewer);
    }
    out += (k / c) * Polynomial::term(rest);
  }
  quotient = std::move(out);
  return true;
}

}  // namespace kinelab::symbolic
