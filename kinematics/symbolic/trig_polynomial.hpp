// Expressions in a robot's joint variables, as forward kinematics makes them: sums of terms, each
// a number times cosines and sines of sums of angles (joint angles and kept angle parameters such
// as alpha2 or the theta offsets), slide variables and kept lengths (a1, d3). A product of
// Denavit-Hartenberg transforms is a polynomial in these factors, so multiplying out needs no
// general algebra: terms are kept sorted and merged, sin^2 is written 1 - cos^2 as it arises (the
// canonical form), and a pass writes c1 c2 - s1 s2 as cos(q1+q2). Numbers stay doubles; |c| < 1e-12
// counts as zero.
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kinelab::symbolic {

/// One factor of a term.
struct Factor {
  /// In the order a term prints its factors: "a1*cos(q1)", "d3".
  /// (a slide before a kept length: "d3 + e5")
  enum class Kind : std::uint8_t {
    Slide,      ///< joint `index`'s variable, a prismatic joint's
    Parameter,  ///< kept length parameter `index`
    Cos,        ///< cos of the sum of the joint angles in `joints` and the kept angles in `parameters`
    Sin,        ///< sin of that sum
  };
  Kind kind = Kind::Cos;
  std::uint64_t index = 0;       ///< Parameter and Slide: which
  std::uint64_t joints = 0;      ///< Cos and Sin: bit j for joint j's angle
  std::uint64_t parameters = 0;  ///< Cos and Sin: bit k for kept angle parameter k
  auto operator<=>(const Factor&) const = default;

  static Factor length(std::uint64_t parameter) { return {Kind::Parameter, parameter, 0, 0}; }
  static Factor slide(std::uint64_t joint) { return {Kind::Slide, joint, 0, 0}; }
  static Factor cos(std::uint64_t joints, std::uint64_t parameters) { return {Kind::Cos, 0, joints, parameters}; }
  static Factor sin(std::uint64_t joints, std::uint64_t parameters) { return {Kind::Sin, 0, joints, parameters}; }
  bool isTrig() const { return kind == Kind::Cos || kind == Kind::Sin; }
};

/// A coefficient this small is rounding, not a term (and a magnitude this close to 1 is 1).
inline constexpr double kZeroCoefficient = 1e-12;

/// Factors with their exponents (at least 1), sorted by factor: the key of a term.
using Monomial = std::vector<std::pair<Factor, int>>;

/// The product of two monomials (exponents added, still sorted).
Monomial times(const Monomial& a, const Monomial& b);
/// `m` without `power` powers of `f` into `rest`; false when `f` has fewer in it.
bool without(const Monomial& m, const Factor& f, int power, Monomial& rest);

class Polynomial {
 public:
  Polynomial() = default;
  static Polynomial constant(double value);
  static Polynomial factor(Factor f);
  static Polynomial term(const Monomial& m);  ///< 1 times the factors

  const std::map<Monomial, double>& terms() const { return terms_; }
  bool isZero() const { return terms_.empty(); }
  /// The number this is when it has no factors (0 when empty); false otherwise.
  bool isConstant(double* value = nullptr) const;

  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double k, const Polynomial& p);

  /// The value at joint values q (rad or m, one per joint) and parameter values.
  double evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const;

  /// c_A c_B - s_A s_B -> c_{A+B} and s_A c_B + c_A s_B -> s_{A+B} (A and B disjoint sets of
  /// angles), wherever a term and its partner with the same rest and coefficient arise.
  Polynomial withAngleSums() const;

 private:
  friend struct CommonFactor commonFactor(const Polynomial& p);
  void add(const Monomial& m, double c);
  /// Adds c m with every sin^2 written 1 - cos^2, so that equal values have equal terms.
  void addReduced(Monomial m, double c);
  std::map<Monomial, double> terms_;
};

/// What every term of a polynomial shares: a number (the coefficients' common magnitude, with the
/// sign when all are negative; else 1) and the factors each term has, to their lowest power. `rest`
/// is the polynomial divided by both: 0.5*(cos(q1) + cos(q1+q2)), sin(q5)*(...).
struct CommonFactor {
  double coefficient = 1.0;
  Monomial factors;
  Polynomial rest;
};
CommonFactor commonFactor(const Polynomial& p);

/// The most term products one multiplication may take (the terms of a times those of b).
inline constexpr std::size_t kMaxTermProducts = 500000;

/// Throws std::length_error, naming `what` ("the Jacobian's column 3"), when a * b would take more
/// than kMaxTermProducts products: a result that large is unreadable, and it would take minutes.
void checkProductSize(const Polynomial& a, const Polynomial& b, const std::string& what);

/// p / (c m) when every term of p has the factors of m (to their powers); false otherwise.
bool divideByTerm(const Polynomial& p, const Monomial& m, double c, Polynomial& quotient);

/// Names to print factors with: the joints' (q1, d3, ...) and the kept parameters' (a1, alpha2).
struct SymbolNames {
  std::vector<std::string> joints;
  std::vector<std::string> parameters;
  bool abbreviate = false;  ///< c12 and s12 for cos(q1+q2) and sin(q1+q2)
};

}  // namespace kinelab::symbolic
