// A robot's forward kinematics multiplied out symbolically in its own description: each joint's
// A_i (its D-H row's four factors, its elementary transforms, or the exponential of its screw),
// the cumulative T_0^i, the tool pose, and each joint's axis and a point on it, with each
// parameter a number or a kept symbol.
#pragma once

#include <string>
#include <vector>

#include "robot.hpp"
#include "symbolic_transform.hpp"

namespace kinelab::symbolic {

struct SymbolicForwardKinematics {
  DescriptionKind description = DescriptionKind::DenavitHartenberg;
  DhConvention convention = DhConvention::Standard;  ///< for a D-H table
  Transform base;                                    ///< frame 0 in the world
  /// A_i, one per joint: its D-H row; its elementary transform and the constant ones up to the next
  /// joint's (the first also those before it, the last those after it); or e^[S_i] q_i.
  std::vector<Transform> joint;
  std::vector<Transform> cumulative;     ///< T_0^i = base A_1 ... A_i
  Transform tool;                        ///< the tool pose: T_0^n, what follows the last joint, the tool
  std::vector<Vector3> axes;             ///< each joint's axis in the world frame, at q (a unit vector)
  std::vector<Vector3> points;           ///< a point of each joint's axis, at q
  SymbolNames names;                     ///< the joints' names and the kept parameters' (a1, alpha2, e3)
  std::vector<double> parameter_values;  ///< the robot's values of the kept parameters, for checks
};

/// The names a robot's parameters can be kept by in a description, in order:
/// - D-H, row by row: a1 alpha1 d1 theta1 a2 ... (standard), a0 alpha0 d1 theta1 a1 ... (modified);
/// - elementary transforms: e1 e2 ... by the factor's position (a joint's factor: its offset);
/// - screws: none (their axes stay numbers).
/// Throws std::invalid_argument for D-H when the robot has no table.
std::vector<std::string> parameterNames(const Robot& robot, DescriptionKind description);

/// The robot's product in `description` (its D-H table, its elementary transforms, its screws),
/// parameter k of parameterNames kept as a symbol where kept[k] (a shorter `kept`: the rest are
/// numbers). Throws std::invalid_argument for a D-H robot without a table and a screw with a pitch,
/// std::length_error for a product too large to read.
SymbolicForwardKinematics deriveForwardKinematics(const Robot& robot, DescriptionKind description,
                                                  const std::vector<bool>& kept = {});

/// The three descriptions, for deriveForwardKinematics and parameterNames.
SymbolicForwardKinematics deriveDh(const Robot& robot, const std::vector<bool>& kept);
SymbolicForwardKinematics deriveEts(const Robot& robot, const std::vector<bool>& kept);
SymbolicForwardKinematics deriveScrews(const Robot& robot);
std::vector<std::string> dhParameterNames(const Robot& robot);
std::vector<std::string> etsParameterNames(const Robot& robot);

}  // namespace kinelab::symbolic
