// Symbolic transforms: products, folding, the elementary factor, kept parameters.
#include "symbolic_transform.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace kinelab::symbolic {
namespace {

/// cos and sin of a constant angle, exact at multiples of 90 deg (within 1e-9 rad).
std::pair<double, double> foldedCosSin(double angle) {
  const double quarter = angle / (std::numbers::pi / 2.0);
  const double nearest = std::round(quarter);
  if (std::abs(angle - nearest * std::numbers::pi / 2.0) > 1e-9) return {std::cos(angle), std::sin(angle)};
  switch (((static_cast<long long>(nearest) % 4) + 4) % 4) {
    case 0: return {1.0, 0.0};
    case 1: return {0.0, 1.0};
    case 2: return {-1.0, 0.0};
    default: return {0.0, -1.0};
  }
}

/// cos and sin of an angle: exact numbers for a constant one, else cos(J+P) cos(offset) - ... with
/// the offset's cos and sin folded (so a zero offset leaves cos(J+P) alone).
std::pair<Polynomial, Polynomial> cosSin(const Angle& angle) {
  const auto [co, so] = foldedCosSin(angle.offset);
  if (angle.joints == 0 && angle.parameters == 0) return {Polynomial::constant(co), Polynomial::constant(so)};
  const Polynomial c = Polynomial::factor(Factor::cos(angle.joints, angle.parameters));
  const Polynomial s = Polynomial::factor(Factor::sin(angle.joints, angle.parameters));
  return {co * c - so * s, co * s + so * c};
}

}  // namespace

void checkSize(const Transform& T, const std::string& robot, int joint) {
  std::size_t terms = 0;
  for (const auto& row : T.m)
    for (const Polynomial& p : row) terms += p.terms().size();
  if (terms > kMaxTransformTerms)
    throw std::length_error(robot + ": the product has " + std::to_string(terms) + " terms by joint " +
                            std::to_string(joint + 1) + ", more than " + std::to_string(kMaxTransformTerms) +
                            " can be read; keep fewer parameters as symbols, or derive a shorter chain");
}

double folded(double value) {
  for (const double exact : {0.0, 1.0, -1.0})
    if (std::abs(value - exact) < 1e-9) return exact;
  return value;
}

Transform elementary(int axis, const Angle& turn, const Polynomial& length) {
  Transform T = Transform::identity();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the turn mixes the two axes after it, cyclically
  const auto [c, s] = cosSin(turn);
  T.m[u][u] = c;
  T.m[u][v] = -1.0 * s;
  T.m[v][u] = s;
  T.m[v][v] = c;
  T.m[axis][3] = length;
  return T;
}

Polynomial ParameterTable::length(std::size_t k, const std::string& name, double value) {
  if (!keeps(k)) return Polynomial::constant(value);
  return Polynomial::factor(Factor::length(add(name, value)));
}

Angle ParameterTable::angle(std::size_t k, const std::string& name, double value) {
  if (!keeps(k)) return {0, 0, value};
  const std::uint64_t index = add(name, value);
  // one bit per kept angle in a trig factor
  if (index >= 64)
    throw std::invalid_argument("symbolic kinematics keeps at most 64 parameters with the angles among them; keeping " +
                                name + " passes that");
  return {0, std::uint64_t{1} << index, 0.0};
}

std::uint64_t ParameterTable::add(const std::string& name, double value) {
  names.parameters.push_back(name);
  values.push_back(value);
  return names.parameters.size() - 1;
}

Transform Transform::identity() {
  Transform T;
  for (int i = 0; i < 4; ++i) T.m[i][i] = Polynomial::constant(1.0);
  return T;
}

Transform Transform::numeric(const Eigen::Isometry3d& T) {
  Transform out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.m[i][j] = Polynomial::constant(folded(T.matrix()(i, j)));
  return out;
}

Transform operator*(const Transform& a, const Transform& b) {
  Transform out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        if (!a.m[i][k].isZero() && !b.m[k][j].isZero()) out.m[i][j] += a.m[i][k] * b.m[k][j];
  return out;
}

Transform Transform::withAngleSums() const {
  Transform out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.m[i][j] = m[i][j].withAngleSums();
  return out;
}

Eigen::Matrix4d Transform::evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const {
  Eigen::Matrix4d out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(i, j) = m[i][j].evaluate(q, parameters);
  return out;
}

}  // namespace kinelab::symbolic
