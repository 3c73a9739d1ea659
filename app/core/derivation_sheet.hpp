// What the Derivation panel shows of a robot: the derivation's steps, each read as a formula tree
// for the typesetter, the parameters that can be kept as symbols, and why there is none when the
// derivation fails (too many parameters kept, a description the robot lacks).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "derivation_steps.hpp"
#include "math_node.hpp"
#include "scene_document.hpp"

namespace kinelab {

/// What to derive: the document's robot, in a description, with some parameters kept.
struct DerivationQuery {
  std::shared_ptr<const SceneDocument> document;
  std::vector<std::string> keep;               ///< parameter names kept as symbols (a1, alpha2, e3)
  std::optional<DescriptionKind> description;  ///< the robot's own when empty
  bool abbreviate = false;                     ///< c_12 for cos(q1+q2)

  /// The same derivation: the same robot (by stamp) and the same choices.
  bool sameAs(const DerivationQuery& other) const;
};

struct ParameterChoice {
  std::string name;  ///< "a1", "alpha2", "e3"
  bool kept = false;
};

struct DerivationSheet {
  DerivationQuery query;
  std::shared_ptr<const symbolic::Derivation> derivation;  ///< null when it failed (see problem)
  std::vector<DerivationStep> steps;
  std::vector<typeset::Node> formulas;  ///< steps[i]'s LaTeX read (an empty row where it could not be)
  std::vector<ParameterChoice> parameters;
  std::vector<std::string> joint_names;  ///< as the formulas name the joint variables (q1, d3)
  /// "q1 = shoulder_pan_joint, ...": the robot's own names, where they are too long for a formula
  /// (a URDF's) and the formulas say q1, q2, ... instead; empty when the formulas use them.
  std::string joint_legend;
  DescriptionKind description = DescriptionKind::DenavitHartenberg;
  std::string problem;  ///< why there are no steps, or what was left out; empty when all is well
  double compute_ms = 0;
};

/// Step `step`'s matrix (a transform, a Jacobian or its column, the determinant) at the joint
/// values `q` (the robot's units: rad, m), as LaTeX with four decimals: "A_{1}(q) = [...]". None
/// for a step without one (the definitions, the analytical Jacobians, the IK, the report's notes).
/// Throws std::invalid_argument for a q of the wrong size.
std::optional<std::string> substitutedLatex(const DerivationSheet& sheet, std::size_t step, const Eigen::VectorXd& q);

/// The joint (0-based) a symbol of the sheet's formulas speaks of, as the typesetter reads it
/// ("q" with subscript "2"): a joint variable (q_2, d_3), a parameter of its D-H row (a_2,
/// \alpha_2, \theta_2), its transform or column (A_2, T_0^2, J_2), its axis and point (z_1 and p_1
/// of a standard table, z_2 of a modified one, w_2 and r_2 of the others), or the abbreviations
/// c_2 and s_2. None for the others (c_23 names two joints).
std::optional<int> jointOfSymbol(const DerivationSheet& sheet, const std::string& symbol, const std::string& subscript,
                                 const std::string& superscript);

/// The sheet for `query` (throws Cancelled soon after `cancel`, when given, is set): every part derived (frames,
/// Jacobian with its determinant, analytical Jacobians, IK), the joints named q1, q2, ... where the robot's own names
/// are words. Kept names the description lacks (after an edit of the robot) are said in the problem, and the sheet is
/// derived without them. Never throws for a bad choice: the sheet's problem says what and why.
DerivationSheet deriveSheet(const DerivationQuery& query, const CancelFlag* cancel = nullptr);

}  // namespace kinelab
