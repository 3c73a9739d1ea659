// Polynomials as text: shared factors out of parentheses (a Horner scheme in several variables),
// numbers as the robot file writes them, SymPy's syntax or LaTeX, and long results with their
// repeated sums named.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <map>

#include "decimal_text.hpp"
#include "polynomial_text.hpp"

namespace kinelab::symbolic {
namespace {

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

/// The factor as text; `parenthesised` writes a one-symbol trig argument in parentheses too
/// ("\\cos(q_{6})"), for LaTeX factors a group follows: "\\cos q_{6} \\left(...\\right)" would
/// read as cos(q6 (...)).
std::string factorWritten(const Factor& f, const SymbolNames& names, Notation notation, bool parenthesised) {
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
    const bool single = std::popcount(f.joints) + std::popcount(f.parameters) == 1 && !parenthesised;
    return std::string(cos ? "\\cos" : "\\sin") + (single ? " " + angle : "(" + angle + ")");
  }
  const std::string& name = f.kind == Factor::Kind::Slide ? names.joints.at(f.index) : names.parameters.at(f.index);
  return latex ? latexSymbol(name) : name;
}

std::string powerText(const Factor& f, int exponent, const SymbolNames& names, Notation notation, bool parenthesised) {
  const std::string base = factorWritten(f, names, notation, parenthesised);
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

std::string monomialText(const Monomial& m, const SymbolNames& names, Notation notation, bool parenthesised = false) {
  std::string out;
  for (const auto& [f, exponent] : m)
    out += (out.empty()                    ? ""
            : notation == Notation::Python ? "*"
                                           : " ") +
           powerText(f, exponent, names, notation, parenthesised);
  return out;
}

/// "0.5*cos(q1)", "cos(q1)", "0.5": a magnitude (no sign) times factors.
std::string scaledText(double magnitude, const std::string& factors, Notation notation) {
  if (factors.empty()) return coefficientText(magnitude);
  if (std::abs(magnitude - 1.0) < kZeroCoefficient) return factors;
  return coefficientText(magnitude) + (notation == Notation::Python ? "*" : " ") + factors;
}

/// A term as printed: coefficient * factors * (sum), the sum empty for a plain term.
struct Term {
  double coefficient = 1.0;
  Monomial factors;
  std::vector<Term> sum;
};

/// Names given to sums (u1, u2), by the sum's Python text with its first term positive.
using SumNames = std::map<std::string, std::string>;

std::string termsText(const std::vector<Term>& terms, const SymbolNames& names, Notation notation,
                      const SumNames* named = nullptr);

/// The sum with its first term positive, and the sign that takes it there.
std::pair<std::vector<Term>, double> positiveFirst(std::vector<Term> sum) {
  if (sum.empty() || sum.front().coefficient > 0.0) return {std::move(sum), 1.0};
  for (Term& t : sum) t.coefficient = -t.coefficient;
  return {std::move(sum), -1.0};
}

/// The sum with every sum inside it, and then itself, turned first term positive (the signs
/// moved onto the terms outside): equal sums and their negatives get one form, S = sign * form.
std::pair<std::vector<Term>, double> canonical(std::vector<Term> sum) {
  for (Term& t : sum) {
    if (t.sum.empty()) continue;
    auto [inner, sign] = canonical(std::move(t.sum));
    t.sum = std::move(inner);
    t.coefficient *= sign;
  }
  return positiveFirst(std::move(sum));
}

std::string sumKey(const std::vector<Term>& sum, const SymbolNames& names) {
  return termsText(canonical(sum).first, names, Notation::Python);
}

/// The name of t's parenthesised sum and the sign it is written with, if it has one.
const std::string* sumName(const Term& t, const SymbolNames& names, const SumNames* named, double& sign) {
  if (!named || t.sum.empty()) return nullptr;
  const auto [form, form_sign] = canonical(t.sum);
  const auto found = named->find(termsText(form, names, Notation::Python));
  if (found == named->end()) return nullptr;
  sign = form_sign;
  return &found->second;
}

/// The term's magnitude as text; `negative` is its sign as written.
std::string termText(const Term& t, const SymbolNames& names, Notation notation, const SumNames* named,
                     bool& negative) {
  const bool python = notation == Notation::Python;
  std::string factors = monomialText(t.factors, names, notation);
  double sign = 1.0;
  if (const std::string* name = sumName(t, names, named, sign)) {
    // LaTeX puts the name first: "u_{1} \\cos q_{6}", as "\\cos q_{6} u_{1}" would read cos(q6 u1)
    factors = python ? factors + (factors.empty() ? "" : "*") + *name
                     : latexSymbol(*name) + (factors.empty() ? "" : " " + factors);
  } else if (!t.sum.empty()) {
    const std::string group =
        (python ? "(" : "\\left(") + termsText(t.sum, names, notation, named) + (python ? ")" : "\\right)");
    // in LaTeX, "\\cos(q_{6}) \\left(...\\right)": the group is not the trig function's argument
    if (!python) factors = monomialText(t.factors, names, notation, true);
    factors += (factors.empty() ? "" : python ? "*" : " ") + group;
  }
  negative = (t.coefficient < 0.0) != (sign < 0.0);
  return scaledText(std::abs(t.coefficient), factors, notation);
}

/// The terms joined by + and -.
std::string termsText(const std::vector<Term>& terms, const SymbolNames& names, Notation notation,
                      const SumNames* named) {
  std::string out;
  for (const Term& t : terms) {
    bool negative = false;
    const std::string magnitude = termText(t, names, notation, named, negative);
    out += out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    out += magnitude;
  }
  return out;
}

/// How often each parenthesised sum occurs (by sumKey), and the order they first occur in.
void countSums(const std::vector<Term>& terms, const SymbolNames& names, std::map<std::string, int>& count,
               std::vector<std::string>& order) {
  for (const Term& t : terms) {
    if (t.sum.empty()) continue;
    const std::string key = sumKey(t.sum, names);
    if (count[key]++ == 0) order.push_back(key);
    countSums(t.sum, names, count, order);
  }
}

/// The sum whose key is `key`, first term positive, found again in the trees.
const std::vector<Term>* findSum(const std::vector<Term>& terms, const std::string& key, const SymbolNames& names,
                                 std::vector<Term>& storage) {
  for (const Term& t : terms) {
    if (t.sum.empty()) continue;
    if (sumKey(t.sum, names) == key) {
      storage = canonical(t.sum).first;
      return &storage;
    }
    if (const std::vector<Term>* inner = findSum(t.sum, key, names, storage)) return inner;
  }
  return nullptr;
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
  if (std::abs(std::abs(common.coefficient) - 1.0) > kZeroCoefficient || !common.factors.empty())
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

std::string coefficientText(double value) {
  char text[32];
  const int digits = std::min(shortestGeneralPrecision(value), 13);
  const auto [end, error] = formatDouble(text, text + sizeof text, value, digits);
  return error == std::errc{} ? std::string(text, end) : std::to_string(value);
}

std::string factorText(const Factor& f, const SymbolNames& names, Notation notation) {
  return factorWritten(f, names, notation, false);
}

std::string text(const Polynomial& p, const SymbolNames& names, Notation notation) {
  return p.isZero() ? "0" : termsText(collected(p), names, notation);
}

NamedText textWithNamedSums(const std::vector<Polynomial>& entries, const SymbolNames& names, Notation notation,
                            std::size_t min_characters) {
  std::vector<std::vector<Term>> trees;
  std::map<std::string, int> count;
  std::vector<std::string> order;
  for (const Polynomial& p : entries) {
    trees.push_back(collected(p));
    countSums(trees.back(), names, count, order);
  }
  SumNames named;
  for (const std::string& key : order)
    if (count[key] >= 2 && key.size() >= min_characters) named[key] = "u" + std::to_string(named.size() + 1);
  NamedText out;
  for (std::size_t e = 0; e < entries.size(); ++e)
    out.entries.push_back(entries[e].isZero() ? "0" : termsText(trees[e], names, notation, &named));
  for (const std::string& key : order) {
    const auto name = named.find(key);
    if (name == named.end()) continue;
    std::vector<Term> storage;
    for (const std::vector<Term>& tree : trees)
      if (const std::vector<Term>* sum = findSum(tree, key, names, storage)) {
        out.definitions.push_back({name->second, termsText(*sum, names, notation, &named)});
        break;
      }
  }
  return out;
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
