// A robot's derivation in one value, for the command line and the panel: its product in a
// description (its own, or the one asked for: a D-H table derived by common normals for a URDF,
// with the free choices named), the geometric Jacobian and its task block's determinant, with the
// parameters the caller names kept as symbols.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot.hpp"
#include "ik_formulas.hpp"
#include "symbolic_analytical.hpp"
#include "symbolic_jacobian.hpp"

namespace kinelab::symbolic {

struct DerivationRequest {
  std::vector<std::string> keep;  ///< parameter names (a1, alpha2, e3) kept as symbols
  bool keep_all = false;          ///< every parameter that is not a joint variable's name
  bool determinant = true;        ///< also the task block's determinant (the costliest part)
  bool analytical = false;        ///< also the analytical Jacobians (ZYZ and roll-pitch-yaw)
  bool ik = false;                ///< also the closed-form IK formulas
  /// The joints named q1, q2, ... where any of the robot's own names is a word (a URDF's
  /// shoulder_pan_joint), so that a typeset formula stays readable.
  bool numbered_joints = false;
  /// The description to multiply out (default: the robot's own; a URDF's is its elementary
  /// transforms, the origins as numbers) and, for D-H, the convention (default: the table's own).
  std::optional<DescriptionKind> description;
  std::optional<DhConvention> convention;

  // Setters for one-line requests: DerivationRequest{}.keeping({"a1", "a2"}).numbersOnly().
  DerivationRequest& keeping(std::vector<std::string> names) {
    keep = std::move(names);
    return *this;
  }
  DerivationRequest& keepingAll() {
    keep_all = true;
    return *this;
  }
  DerivationRequest& withoutDeterminant() {
    determinant = false;
    return *this;
  }
  DerivationRequest& as(DescriptionKind kind) {
    description = kind;
    return *this;
  }
};

struct Derivation {
  explicit Derivation(Robot robot_) : robot(std::move(robot_)) {}
  Robot robot;                             ///< the robot multiplied out (with the derived table)
  bool derived_table = false;              ///< the D-H table was derived from another description
  std::vector<std::string> table_choices;  ///< the free choices made deriving it
  std::vector<std::string> not_kept;       ///< parameters keep_all left as numbers, and why
  bool joints_numbered = false;            ///< numbered_joints renamed them (robot.jointNames() has their own)
  SymbolicForwardKinematics fk;
  SymbolicJacobian jacobian;
  TaskDeterminant determinant;
  std::optional<SymbolicAnalyticalJacobian> zyz, rpy;
  std::optional<IkFormulas> ik;
};

/// A kept name the description does not have, or a joint's variable asked to be kept.
struct KeepError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Throws KeepError naming a kept name the description does not have (and the names it does),
/// std::invalid_argument for more than 64 kept angles, and std::length_error for a product too
/// large to read (a long general chain, or too many parameters kept).
Derivation derive(const Robot& robot, const DerivationRequest& request = {});

/// A joint's name as a SymPy symbol: letters, digits and '_' only, not starting with a digit, not
/// a name SymPy reads as something else (beta, gamma, E, I, N, S, pi, lambda), and none of the
/// derivation's own symbols (phi, theta, psi, roll, pitch, yaw, px, py, pz, c2, s2, u1, u2, ...):
/// "joint-1" -> "joint_1", "2nd" -> "q_2nd", "lambda" -> "lambda_", "yaw" -> "yaw_".
std::string pythonSymbol(const std::string& name);

}  // namespace kinelab::symbolic
