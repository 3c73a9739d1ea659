// The geometric Jacobian of a symbolic product, column by column as the report writes it (eq.
// 3.1-3.22): a revolute joint's column is z_{i-1} x (p - p_{i-1}) over z_{i-1}, a prismatic joint's
// z_{i-1} over 0, from the joint's axis and a point on it; and the determinant of its square task
// block with the set where it vanishes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "symbolic_chain.hpp"

namespace kinelab::symbolic {

struct JacobianColumn {
  Vector3 axis;     ///< z_{i-1}: the joint's axis in the base frame (standard D-H; z_i in modified)
  Vector3 origin;   ///< p_{i-1}: a point of the axis
  Vector3 linear;   ///< rows vx vy vz
  Vector3 angular;  ///< rows wx wy wz
};

/// The rows' names, in order: vx vy vz wx wy wz (linear velocity of the tool point, angular velocity).
inline constexpr std::array<const char*, 6> kJacobianRowNames{"vx", "vy", "vz", "wx", "wy", "wz"};

struct SymbolicJacobian {
  std::vector<JacobianColumn> columns;  ///< one per joint
  /// Row r (0-5, as kJacobianRowNames) of column c.
  const Polynomial& entry(int row, int column) const;
};

/// J_base of the derived product: 6 x dof, the tool point's velocity and the angular velocity in
/// the base frame. `robot` is the one `fk` was derived from (its joints' types).
SymbolicJacobian deriveGeometricJacobian(const Robot& robot, const SymbolicForwardKinematics& fk);

/// det of the square block of J a singularity analysis looks at: the rows that are not
/// identically zero, linear ones first, as many as there are joints (the SCARA's vx vy vz wz, the
/// planar arm's vx vy, all six for a six-joint arm). With more such rows than joints it is the
/// task block of the position first: where it vanishes that task is singular, though the whole J
/// may keep its rank (the planar arm's wz row).
struct TaskDeterminant {
  std::vector<int> rows;  ///< empty when there is no square block or it is too large; `why_none` says why
  std::string why_none;
  Polynomial value;       ///< with angle sums written as such
  CommonFactor factored;  ///< its common factor, each of which names a singular set
};
TaskDeterminant squareBlockDeterminant(const SymbolicJacobian& J);

/// "sin(q2) = 0" or "sin(q5) = 0 or a*cos(q2) + ... = 0": where the determinant vanishes, one
/// condition per common factor and one for the rest; "never" for a nonzero constant.
std::string singularSetText(const TaskDeterminant& det, const SymbolNames& names);

}  // namespace kinelab::symbolic
