// Polynomials in the sines and cosines of angle sums: sorted terms, products, angle sums, text.
#include "trig_polynomial.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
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
        if (std::abs(terms[merged] += k) < kZero) terms.erase(merged);
        return true;
      }
  return false;
}

/// The robot file's numbers as written (0.4318); a product of them to 13 significant digits, so
/// that 0.4318*0.18645 reads 0.080509645432, not 0.08050964543200004 (2e-16 of rounding).
std::string coefficientText(double value) {
  char text[32];
  const int digits = std::min(shortestGeneralPrecision(value), 13);
  const auto [end, error] = formatDouble(text, text + sizeof text, value, digits);
  return error == std::errc{} ? std::string(text, end) : std::to_string(value);
}

/// The angle of a trig factor: "q1+q2+theta4", or "12" abbreviated (the joints' numbers when they
/// are q1, q2, ...; an angle with a kept parameter in it is never abbreviated).
std::string angleText(const Factor& f, const SymbolNames& names, Notation notation, bool abbreviated) {
  std::string angle;
  auto append = [&](const std::string& name) {
    if (abbreviated)
      angle += name.size() > 1 && name[0] == 'q' ? name.substr(1) : name;
    else
      angle += (angle.empty() ? "" : "+") + (notation == Notation::Latex ? latexSymbol(name) : name);
  };
  for (std::uint64_t bits = f.joints; bits != 0; bits &= bits - 1)
    append(names.joints.at(static_cast<std::size_t>(std::countr_zero(bits))));
  for (std::uint64_t bits = f.parameters; bits != 0; bits &= bits - 1)
    append(names.parameters.at(static_cast<std::size_t>(std::countr_zero(bits))));
  return angle;
}

std::string powerText(const Factor& f, int exponent, const SymbolNames& names, Notation notation) {
  const std::string base = factorText(f, names, notation);
  if (exponent == 1) return base;
  const std::string e = std::to_string(exponent);
  if (notation == Notation::Python) return base + "**" + e;
  // \sin^{2}(q_{1}) as a mathematician writes it; c_{1}^{2} and a_{1}^{2} otherwise.
  if (f.isTrig() && base.starts_with('\\')) {
    const std::size_t name_end = base.find_first_of("( ");
    return base.substr(0, name_end) + "^{" + e + "}" + base.substr(name_end);
  }
  return base + "^{" + e + "}";
}

std::string monomialText(const Monomial& m, const SymbolNames& names, Notation notation) {
  std::string out;
  for (const auto& [f, exponent] : m)
    out += (out.empty() ? "" : notation == Notation::Python ? "*" : " ") + powerText(f, exponent, names, notation);
  return out;
}

/// "0.5*cos(q1)", "cos(q1)", "0.5": a magnitude (no sign) times factors.
std::string scaledText(double magnitude, const std::string& factors, Notation notation) {
  if (factors.empty()) return coefficientText(magnitude);
  if (std::abs(magnitude - 1.0) < kZero) return factors;
  return coefficientText(magnitude) + (notation == Notation::Python ? "*" : " ") + factors;
}

/// A term as printed: coefficient * factors * (sum), the sum empty for a plain term.
struct Term {
  double coefficient = 1.0;
  Monomial factors;
  std::vector<Term> sum;
};

std::string termsText(const std::vector<Term>& terms, const SymbolNames& names, Notation notation);

std::string termText(const Term& t, const SymbolNames& names, Notation notation) {
  std::string factors = monomialText(t.factors, names, notation);
  if (!t.sum.empty()) {
    const bool python = notation == Notation::Python;
    const std::string group =
        (python ? "(" : "\\left(") + termsText(t.sum, names, notation) + (python ? ")" : "\\right)");
    factors += (factors.empty() ? "" : python ? "*" : " ") + group;
  }
  return scaledText(std::abs(t.coefficient), factors, notation);
}

/// The terms joined by + and -.
std::string termsText(const std::vector<Term>& terms, const SymbolNames& names, Notation notation) {
  std::string out;
  for (const Term& t : terms) {
    const bool negative = t.coefficient < 0.0;
    out += out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    out += termText(t, names, notation);
  }
  return out;
}

/// The terms as they are, more factors first, the constant last.
std::vector<Term> flatTerms(const Polynomial& p) {
  std::vector<Term> out;
  for (const auto& [m, c] : p.terms()) out.push_back({c, m, {}});
  std::stable_sort(out.begin(), out.end(),
                   [](const Term& a, const Term& b) { return a.factors.size() > b.factors.size(); });
  return out;
}

/// The factor in most terms (at least two), ties going to the later joint's: the one to take out
/// of parentheses first, as a matrix product nests them (cos(q6)*(...) - sin(q6)*(...)).
bool mostSharedFactor(const Polynomial& p, Factor& best) {
  std::map<Factor, int> count;
  for (const auto& [m, c] : p.terms())
    for (const auto& [f, exponent] : m) ++count[f];
  int most = 1;
  for (const auto& [f, n] : count)
    if (n > most || (n == most && n > 1 && std::bit_width(f.joints) > std::bit_width(best.joints))) {
      most = n;
      best = f;
    }
  return most > 1;
}

/// `factor` times the terms: into the one term, or in front of their parentheses (its sign out).
Term timesFactor(const Factor& factor, std::vector<Term> terms) {
  if (terms.size() == 1) {
    Term t = std::move(terms.front());
    t.factors = times(t.factors, {{factor, 1}});
    return t;
  }
  const bool negative = std::all_of(terms.begin(), terms.end(), [](const Term& t) { return t.coefficient < 0.0; });
  if (negative)
    for (Term& t : terms) t.coefficient = -t.coefficient;
  return {negative ? -1.0 : 1.0, {{factor, 1}}, std::move(terms)};
}

/// The polynomial with shared factors taken out of parentheses, greedily: what all terms share
/// first (0.5*(...)), then the factor in most terms, again within each group (Horner's scheme in
/// several variables). The value is the same; the text is shorter.
std::vector<Term> collected(const Polynomial& p) {
  if (p.terms().size() < 2) return flatTerms(p);
  const CommonFactor common = commonFactor(p);
  if (std::abs(std::abs(common.coefficient) - 1.0) > kZero || !common.factors.empty())
    return {{common.coefficient, common.factors, collected(common.rest)}};
  Factor f;
  if (!mostSharedFactor(p, f)) return flatTerms(p);
  Polynomial having, others;  // the terms with f (divided by it) and the rest
  for (const auto& [m, c] : p.terms()) {
    Monomial rest;
    if (without(m, f, 1, rest))
      having += c * Polynomial::term(rest);
    else
      others += c * Polynomial::term(m);
  }
  std::vector<Term> out{timesFactor(f, collected(having))};
  for (Term& t : collected(others)) out.push_back(std::move(t));
  return out;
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
  if (std::abs(terms_[m] += c) < kZero) terms_.erase(m);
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
  for (const auto& [ma, ca] : a.terms_)
    for (const auto& [mb, cb] : b.terms_) out.addReduced(times(ma, mb), ca * cb);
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
        value = f.kind == Factor::Kind::Slide ? q.at(f.index) : parameters.at(f.index);
      }
      for (int e = 0; e < exponent; ++e) term *= value;
    }
    total += term;
  }
  return total;
}

Polynomial Polynomial::withAngleSums() const {
  Polynomial out = *this;
  while (rewriteOneAngleSum(out.terms_)) {
  }
  return out;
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

std::string factorText(const Factor& f, const SymbolNames& names, Notation notation) {
  const bool latex = notation == Notation::Latex;
  if (f.isTrig()) {
    const bool cos = f.kind == Factor::Kind::Cos;
    if (names.abbreviate && f.parameters == 0) {
      const std::string angle = angleText(f, names, notation, true);
      return std::string(cos ? "c" : "s") + (latex ? "_{" + angle + "}" : angle);
    }
    const std::string angle = angleText(f, names, notation, false);
    if (!latex) return std::string(cos ? "cos(" : "sin(") + angle + ")";
    // \cos q_{1} for one symbol, \cos(q_{1}+q_{2}) for a sum
    const bool single = std::popcount(f.joints) + std::popcount(f.parameters) == 1;
    return std::string(cos ? "\\cos" : "\\sin") + (single ? " " + angle : "(" + angle + ")");
  }
  const std::string& name = f.kind == Factor::Kind::Slide ? names.joints.at(f.index) : names.parameters.at(f.index);
  return latex ? latexSymbol(name) : name;
}

std::string text(const Polynomial& p, const SymbolNames& names, Notation notation) {
  return p.isZero() ? "0" : termsText(collected(p), names, notation);
}

std::string latexSymbol(const std::string& name) {
  static constexpr const char* kGreek[] = {"alpha", "beta", "gamma", "delta", "theta", "phi", "psi", "lambda"};
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  const std::string stem = name.substr(0, digits), number = name.substr(digits);
  const bool letters = !stem.empty() && std::all_of(stem.begin(), stem.end(),
                                                    [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
  if (letters && (stem.size() == 1 || std::find(std::begin(kGreek), std::end(kGreek), stem) != std::end(kGreek))) {
    const std::string letter = stem.size() == 1 ? stem : "\\" + stem;
    return number.empty() ? letter : letter + "_{" + number + "}";
  }
  std::string escaped;
  for (const char c : name) escaped += c == '_' ? std::string("\\_") : std::string(1, c);
  return "\\mathrm{" + escaped + "}";
}

}  // namespace kinelab::symbolic
