// A robot's derivation in one value, for the command line and the panel: its D-H product (the
// robot's own table, or one derived by common normals for a URDF, ETS or screw robot, with the
// free choices named), the geometric Jacobian and its task block's determinant, with the
// parameters the caller names kept as symbols.
#pragma once

#include <string>
#include <vector>

#include "robot.hpp"
#include "symbolic_jacobian.hpp"

namespace kinelab::symbolic {

struct DerivationRequest {
  std::vector<std::string> keep;  ///< parameter names (a1, alpha2, d3, theta4) kept as symbols
  bool keep_all = false;          ///< every parameter that is not a joint variable's name
  bool determinant = true;        ///< also the task block's determinant (the costliest part)
};

struct Derivation {
  explicit Derivation(Robot dh_robot) : robot(std::move(dh_robot)) {}
  Robot robot;                             ///< the D-H robot multiplied out
  bool derived_table = false;              ///< the table was derived from another description
  std::vector<std::string> table_choices;  ///< the free choices made deriving it
  std::vector<std::string> not_kept;       ///< parameters keep_all left as numbers, and why
  SymbolicForwardKinematics fk;
  SymbolicJacobian jacobian;
  TaskDeterminant determinant;
};

/// Throws std::invalid_argument naming a kept name the robot's table does not have (and the names
/// it does), and for more than 64 joints.
Derivation derive(const Robot& robot, const DerivationRequest& request = {});

/// The names a D-H robot's parameters can be kept by, row by row: a1 alpha1 d1 theta1 a2 ... in
/// the standard convention, a0 alpha0 d1 theta1 a1 ... in the modified one.
std::vector<std::string> parameterNames(const Robot& dh_robot);

/// A joint's name as a SymPy symbol: letters, digits and '_' only, not starting with a digit, and
/// not a name SymPy reads as something else (beta, gamma, E, I, N, S, pi, lambda): "joint-1" ->
/// "joint_1", "2nd" -> "q_2nd", "lambda" -> "lambda_".
std::string pythonSymbol(const std::string& name);

}  // namespace kinelab::symbolic
