// Elementary transform sequences as symbolic products: each joint's A_i is its own factor and the
// constant ones up to the next joint's (the first also takes those before it, the last those after
// it), as D-H's Rz(theta) Tz(d) Tx(a) Rx(alpha) and the report's A_i = Rz(q1) Ty(a1) group them.
#include "symbolic_chain.hpp"

namespace kinelab::symbolic {
namespace {

std::string etsParameterName(std::size_t position) { return "e" + std::to_string(position + 1); }

/// Factor k of the sequence: its number kept as e_{k+1} where asked; a joint's factor carries
/// the joint's variable (rad or m) plus that number as its offset.
Transform factorTransform(const ElementaryTransform& f, std::size_t k, ParameterTable& table) {
  const int axis = static_cast<int>(f.axis);
  if (f.rotation) {
    Angle angle = table.angle(k, etsParameterName(k), f.value);
    if (f.isJoint()) angle.joints = std::uint64_t{1} << f.joint;
    return elementary(axis, angle, Polynomial{});
  }
  Polynomial length = table.length(k, etsParameterName(k), f.value);
  if (f.isJoint()) length = Polynomial::factor(Factor::slide(static_cast<std::uint64_t>(f.joint))) + length;
  return elementary(axis, Angle{}, length);
}

}  // namespace

std::vector<std::string> etsParameterNames(const Robot& robot) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < robot.ets().size(); ++k) names.push_back(etsParameterName(k));
  return names;
}

SymbolicForwardKinematics deriveEts(const Robot& robot, const std::vector<bool>& kept) {
  SymbolicForwardKinematics out;
  out.description = DescriptionKind::ElementaryTransforms;
  out.base = Transform::numeric(robot.base());
  ParameterTable table{out.names, out.parameter_values, kept};
  Transform T = out.base;
  Transform current = Transform::identity();  // the A_i being built
  const ElementaryTransformSequence& ets = robot.ets();
  for (std::size_t k = 0; k < ets.size(); ++k) {
    if (ets[k].isJoint() && ets[k].joint > 0) {  // joint i's factor closes A_{i-1}
      out.joint.push_back(current);
      T = T * current;
      out.cumulative.push_back(T);
      checkSize(T, robot.name(), ets[k].joint - 1);
      current = Transform::identity();
    }
    if (ets[k].isJoint()) {
      // the joint moves along or about its factor's axis, in the frame the factor starts from
      const Transform before = T * current;
      out.axes.push_back(before.column(static_cast<int>(ets[k].axis)));
      out.points.push_back(before.column(3));
    }
    current = current * factorTransform(ets[k], k, table);
  }
  out.joint.push_back(current);  // the last joint's A_n ends the sequence (the report's Rz(q4) Rx(pi))
  T = T * current;
  out.cumulative.push_back(T);
  out.tool = T * Transform::numeric(robot.tool());
  return out;
}

}  // namespace kinelab::symbolic
