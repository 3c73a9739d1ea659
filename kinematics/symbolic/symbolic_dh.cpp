// D-H rows as symbolic transforms and their product.
#include "symbolic_dh.hpp"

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

double folded(double value) {
  for (const double exact : {0.0, 1.0, -1.0})
    if (std::abs(value - exact) < 1e-9) return exact;
  return value;
}

/// A constant angle or a joint's: the joints' angles and kept angle parameters in it (bit masks)
/// plus a number.
struct Angle {
  std::uint64_t joints = 0, parameters = 0;
  double offset = 0.0;
};

/// cos and sin of an angle: exact numbers for a constant one, else cos(J+P) cos(offset) - ... with
/// the offset's cos and sin folded (so a zero offset leaves cos(J+P) alone).
std::pair<Polynomial, Polynomial> cosSin(const Angle& angle) {
  const auto [co, so] = foldedCosSin(angle.offset);
  if (angle.joints == 0 && angle.parameters == 0) return {Polynomial::constant(co), Polynomial::constant(so)};
  const Polynomial c = Polynomial::factor(Factor::cos(angle.joints, angle.parameters));
  const Polynomial s = Polynomial::factor(Factor::sin(angle.joints, angle.parameters));
  return {co * c - so * s, co * s + so * c};
}

/// Builds the kept parameters' symbols as it meets them.
struct ParameterTable {
  SymbolNames& names;
  std::vector<double>& values;
  Polynomial length(const std::string& name, double value, bool keep) {
    if (!keep) return Polynomial::constant(value);
    return Polynomial::factor(Factor::length(add(name, value)));
  }
  /// A constant angle as a number, or as a kept symbol (alpha1) that cos and sin are taken of.
  Angle angle(const std::string& name, double value, bool keep) {
    if (!keep) return {0, 0, value};
    const std::uint64_t index = add(name, value);
    // one bit per kept angle in a trig factor
    if (index >= 64)
      throw std::invalid_argument("symbolic kinematics keeps at most 64 parameters; " + name + " is one more");
    return {0, std::uint64_t{1} << index, 0.0};
  }
  std::uint64_t add(const std::string& name, double value) {
    names.parameters.push_back(name);
    values.push_back(value);
    return names.parameters.size() - 1;
  }
};

/// A turn about base axis `axis` (its cos and sin) with a shift `length` along it: Rz(theta) Tz(d)
/// for axis 2, Rx(alpha) Tx(a) for axis 0. The turn mixes the two axes after it, cyclically.
Transform screw(int axis, const Angle& turn, const Polynomial& length) {
  Transform T = Transform::identity();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const auto [c, s] = cosSin(turn);
  T.m[u][u] = c;
  T.m[u][v] = -1.0 * s;
  T.m[v][u] = s;
  T.m[v][v] = c;
  T.m[axis][3] = length;
  return T;
}

Transform rowTransform(const Robot& robot, int j, const KeptParameters& keep, ParameterTable& table) {
  const DhTable& dh = *robot.dh();
  const DhRow& row = dh.rows[static_cast<std::size_t>(j)];
  const bool standard = dh.convention == DhConvention::Standard;
  auto name = [&](int which) { return parameterName(dh.convention, j, which); };
  const Polynomial a = table.length(name(0), row.a, keep[0]);
  const Angle alpha = table.angle(name(1), row.alpha, keep[1]);
  const bool revolute = robot.joints()[static_cast<std::size_t>(j)].isRevolute();
  Polynomial d = table.length(name(2), row.d, keep[2]);  // a slide's offset, added to its variable
  Angle theta = table.angle(name(3), row.theta, keep[3]);
  if (revolute)
    theta.joints = std::uint64_t{1} << j;  // q_j + theta_j: cos(q1+theta1) stays one factor
  else
    d = Polynomial::factor(Factor::slide(static_cast<std::uint64_t>(j))) + d;
  // Standard: Rz(theta) Tz(d) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a) Rz(theta) Tz(d).
  return standard ? screw(2, theta, d) * screw(0, alpha, a) : screw(0, alpha, a) * screw(2, theta, d);
}

}  // namespace

std::string parameterName(DhConvention convention, int j, int which) {
  static constexpr std::array<const char*, 4> kStems{"a", "alpha", "d", "theta"};
  // a and alpha belong to the link before the joint in the modified convention: a0, alpha0
  const bool link_before = convention == DhConvention::Modified && which < 2;
  return kStems.at(static_cast<std::size_t>(which)) + std::to_string(link_before ? j : j + 1);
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

SymbolicForwardKinematics deriveForwardKinematics(const Robot& robot, const std::vector<KeptParameters>& kept) {
  if (!robot.dh()) throw std::invalid_argument(robot.name() + " has no D-H table to derive symbolically");
  if (robot.dof() > 64)
    throw std::invalid_argument(robot.name() + " has " + std::to_string(robot.dof()) +
                                " joints; symbolic kinematics takes at most 64");
  SymbolicForwardKinematics out;
  out.names.joints = robot.jointNames();
  ParameterTable table{out.names, out.parameter_values};
  out.convention = robot.dh()->convention;
  out.base = Transform::numeric(robot.base());
  Transform T = out.base;
  for (int j = 0; j < robot.dof(); ++j) {
    const KeptParameters keep =
        j < static_cast<int>(kept.size()) ? kept[static_cast<std::size_t>(j)] : KeptParameters{};
    out.joint.push_back(rowTransform(robot, j, keep, table));
    T = T * out.joint.back();
    out.cumulative.push_back(T);
  }
  out.tool = T * Transform::numeric(robot.tool());
  return out;
}

const Transform& SymbolicForwardKinematics::axisFrame(int j) const {
  if (convention == DhConvention::Modified) return cumulative.at(static_cast<std::size_t>(j));
  return j == 0 ? base : cumulative.at(static_cast<std::size_t>(j - 1));
}

}  // namespace kinelab::symbolic
