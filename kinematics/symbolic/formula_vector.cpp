// Vector algebra on formulas with numeric axes, folding the zeros and units axis-aligned arms give.
#include "formula_vector.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "decimal_text.hpp"
#include "trig_polynomial.hpp"

namespace kinelab::symbolic {
namespace {

bool isOne(const Formula& f) { return f.python == "1"; }

/// The number f is, when it is one ("0.5", "-2"), so that a number times a number is folded.
std::optional<double> numberIn(const Formula& f) {
  if (f.negation_of) {
    const std::optional<double> inner = numberIn(*f.negation_of);
    return inner ? std::optional<double>(-*inner) : std::nullopt;
  }
  double value = 0.0;
  const char* end = f.python.data() + f.python.size();
  const auto [stop, error] = parseDouble(f.python.data(), end, value);
  return error == std::errc{} && stop == end ? std::optional<double>(value) : std::nullopt;
}

/// |k| f, written without a unit factor.
Formula magnitudeTimes(double k, const Formula& f) {
  const double magnitude = std::abs(k);
  if (isOne(f)) return Formula::number(magnitude);
  if (std::abs(magnitude - 1.0) < kZeroCoefficient) return f;
  return Formula::number(magnitude) * f;
}

}  // namespace

Formula combination(const std::vector<std::pair<double, Formula>>& terms) {
  // the numbers among the terms added into one, where the first of them stands
  std::vector<std::pair<double, Formula>> folded;
  std::optional<std::size_t> constant_at;
  double constant = 0.0;
  for (const auto& [k, f] : terms) {
    if (const std::optional<double> value = numberIn(f)) {
      if (!constant_at) constant_at = folded.size(), folded.push_back({0.0, Formula::number(1.0)});
      constant += k * *value;
    } else {
      folded.push_back({k, f});
    }
  }
  if (constant_at) folded[*constant_at].first = constant;
  Formula sum = Formula::number(0.0);
  for (const auto& [k, f] : folded) {
    if (std::abs(k) < kZeroCoefficient || f.isZero()) continue;
    const Formula term = magnitudeTimes(k, f);
    sum = k < 0.0 ? sum - term : sum + term;
  }
  return sum;
}

Formula times(const Formula& a, const Formula& b) {
  if (a.isZero() || b.isZero()) return Formula::number(0.0);
  if (isOne(a)) return b;
  if (isOne(b)) return a;
  return a * b;
}

FormulaVector vectorSymbols(const std::string& stem, const std::string& latex_stem) {
  FormulaVector out;
  const char* axes[] = {"x", "y", "z"};
  const std::string written = latex_stem.empty() ? stem : latex_stem;
  for (int i = 0; i < 3; ++i) out[i] = Formula::symbol(stem + axes[i], written + "_{" + axes[i] + "}");
  return out;
}

FormulaVector plus(const FormulaVector& a, const Eigen::Vector3d& b) {
  const Formula one = Formula::number(1.0);
  FormulaVector out;
  for (int i = 0; i < 3; ++i) out[i] = combination({{1.0, a[i]}, {b[i], one}});
  return out;
}

Formula dot(const Eigen::Vector3d& w, const FormulaVector& a) {
  return combination({{w.x(), a[0]}, {w.y(), a[1]}, {w.z(), a[2]}});
}

Formula bilinear(const Eigen::Matrix3d& M, const FormulaVector& a, const FormulaVector& b) {
  std::vector<std::pair<double, Formula>> terms;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) terms.push_back({M(j, k), times(a[j], b[k])});
  return combination(terms);
}

Formula tripleProduct(const Eigen::Vector3d& w, const FormulaVector& a, const FormulaVector& b) {
  Eigen::Matrix3d M;  // w . (e_j x e_k)
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) M(j, k) = w.dot(Eigen::Vector3d::Unit(j).cross(Eigen::Vector3d::Unit(k)));
  return bilinear(M, a, b);
}

FormulaVector combination(const std::vector<std::pair<Eigen::Vector3d, Formula>>& terms) {
  FormulaVector out;
  for (int i = 0; i < 3; ++i) {
    std::vector<std::pair<double, Formula>> component;
    for (const auto& [k, f] : terms) component.push_back({k[i], f});
    out[i] = combination(component);
  }
  return out;
}

FormulaVector turnedBack(const Eigen::Vector3d& w, const Formula& angle, const FormulaVector& x) {
  const Formula cos = cosine(angle), sin = sine(angle);
  // Rot(w, -t) = w w^T + (I - w w^T) cos t - [w]x sin t, row by row.
  const Eigen::Matrix3d along = w * w.transpose(), across = Eigen::Matrix3d::Identity() - along;
  Eigen::Matrix3d skew;
  skew << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  FormulaVector out;
  for (int i = 0; i < 3; ++i)
    out[i] = combination({{1.0, dot(along.row(i).transpose(), x)},
                          {1.0, times(cos, dot(across.row(i).transpose(), x))},
                          {-1.0, times(sin, dot(skew.row(i).transpose(), x))}});
  return out;
}

Formula angleOnto(const Eigen::Vector3d& w, const FormulaVector& a, const FormulaVector& b) {
  // a.b - (w.a)(w.b) = a^T (I - w w^T) b: the parts across the axis, without terms that cancel
  return atan2(tripleProduct(w, a, b), bilinear(Eigen::Matrix3d::Identity() - w * w.transpose(), a, b));
}

Formula angleOnto(const Eigen::Vector3d& w, const Eigen::Vector3d& a, const FormulaVector& b) {
  // w . (a x b) = (w x a) . b, and a.b - (w.a)(w.b) = (a - (w.a) w) . b
  return atan2(dot(w.cross(a), b), dot(a - w.dot(a) * w, b));
}

}  // namespace kinelab::symbolic
