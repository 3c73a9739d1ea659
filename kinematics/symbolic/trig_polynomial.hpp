// Expressions in a robot's joint variables, as forward kinematics makes them: sums of terms, each
// a number times cosines and sines of sums of joint angles, slide variables and kept robot
// parameters (a1, d3, alpha2). A product of Denavit-Hartenberg transforms is a polynomial in these
// factors, so multiplying out needs no general algebra: terms are kept sorted and merged, and a
// pass writes c1 c2 - s1 s2 as cos(q1+q2). Numbers stay doubles; |c| < 1e-12 counts as zero.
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
  enum class Kind : std::uint8_t {
    Parameter,     ///< kept parameter `index` (a length)
    ParameterCos,  ///< cos of kept angle parameter `index`
    ParameterSin,
    Slide,  ///< joint `index`'s variable, a prismatic joint's
    Cos,    ///< cos of the sum of the joint angles in `index` (bit i: joint i)
    Sin,    ///< sin of that sum
  };
  Kind kind = Kind::Cos;
  std::uint64_t index = 0;
  auto operator<=>(const Factor&) const = default;
};

/// Factors with their exponents (at least 1), sorted by factor: the key of a term.
using Monomial = std::vector<std::pair<Factor, int>>;

class Polynomial {
 public:
  Polynomial() = default;
  static Polynomial constant(double value);
  static Polynomial factor(Factor f);

  const std::map<Monomial, double>& terms() const { return terms_; }
  bool isZero() const { return terms_.empty(); }

  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double k, const Polynomial& p);

  /// The value at joint values q (rad or m, one per joint) and parameter values.
  double evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const;

  /// c_A c_B - s_A s_B -> c_{A+B} and s_A c_B + c_A s_B -> s_{A+B} (A and B disjoint sets of
  /// joints), wherever a term and its partner with the same rest and coefficient arise.
  Polynomial withAngleSums() const;

 private:
  void add(const Monomial& m, double c);
  std::map<Monomial, double> terms_;
};

/// Names to print factors with: the joints' (q1, d3, ...) and the kept parameters' (a1, alpha2).
struct SymbolNames {
  std::vector<std::string> joints;
  std::vector<std::string> parameters;
  bool abbreviate = false;  ///< c12 and s12 for cos(q1+q2) and sin(q1+q2)
};

/// "0.5*cos(q1) + 0.5*cos(q1+q2)", "-sin(q1+q2+q4)", "d3 + 0.25", "0"; numbers in their shortest
/// decimal that reads back (0.4318, not 2159/5000 or 0.43180000000000002).
std::string text(const Polynomial& p, const SymbolNames& names);

}  // namespace kinelab::symbolic
