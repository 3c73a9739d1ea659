// D-H rows as symbolic transforms and their product.
#include <array>

#include "symbolic_chain.hpp"

namespace kinelab::symbolic {
namespace {

std::string dhParameterName(DhConvention convention, int j, int which) {
  static constexpr std::array<const char*, 4> kStems{"a", "alpha", "d", "theta"};
  // a and alpha belong to the link before the joint in the modified convention: a0, alpha0
  const bool link_before = convention == DhConvention::Modified && which < 2;
  return kStems.at(static_cast<std::size_t>(which)) + std::to_string(link_before ? j : j + 1);
}

Transform rowTransform(const Robot& robot, int j, ParameterTable& table) {
  const DhTable& dh = *robot.dh();
  const DhRow& row = dh.rows[static_cast<std::size_t>(j)];
  const std::size_t first = 4 * static_cast<std::size_t>(j);
  auto name = [&](int which) { return dhParameterName(dh.convention, j, which); };
  const Polynomial a = table.length(first, name(0), row.a);
  const Angle alpha = table.angle(first + 1, name(1), row.alpha);
  Polynomial d = table.length(first + 2, name(2), row.d);  // a slide's offset, added to its variable
  Angle theta = table.angle(first + 3, name(3), row.theta);
  if (robot.joints()[static_cast<std::size_t>(j)].isRevolute())
    theta.joints = std::uint64_t{1} << j;  // q_j + theta_j: cos(q1+theta1) stays one factor
  else
    d = Polynomial::factor(Factor::slide(static_cast<std::uint64_t>(j))) + d;
  // Standard: Rz(theta) Tz(d) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a) Rz(theta) Tz(d).
  const Transform z = elementary(2, theta, d), x = elementary(0, alpha, a);
  return dh.convention == DhConvention::Standard ? z * x : x * z;
}

}  // namespace

std::vector<std::string> dhParameterNames(const Robot& robot) {
  std::vector<std::string> names;
  for (int j = 0; j < robot.dof(); ++j)
    for (int which = 0; which < 4; ++which) names.push_back(dhParameterName(robot.dh()->convention, j, which));
  return names;
}

SymbolicForwardKinematics deriveDh(const Robot& robot, const std::vector<bool>& kept) {
  SymbolicForwardKinematics out;
  out.description = DescriptionKind::DenavitHartenberg;
  out.convention = robot.dh()->convention;
  out.base = Transform::numeric(robot.base());
  ParameterTable table{out.names, out.parameter_values, kept};
  Transform T = out.base;
  for (int j = 0; j < robot.dof(); ++j) {
    out.joint.push_back(rowTransform(robot, j, table));
    // the joint turns about z_{j-1} (standard: before its row) or z_j (modified: within it)
    const Transform before = T;
    T = T * out.joint.back();
    const Transform& on_axis = out.convention == DhConvention::Standard ? before : T;
    out.axes.push_back(on_axis.column(2));
    out.points.push_back(on_axis.column(3));
    out.cumulative.push_back(T);
    checkSize(T, robot.name(), j);
  }
  out.tool = T * Transform::numeric(robot.tool());
  return out;
}

}  // namespace kinelab::symbolic
