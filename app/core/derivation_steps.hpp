// A derivation as the steps a reader follows, each a LaTeX fragment with what it speaks of: A_1,
// T_0^1, A_2, T_0^2, ..., the tool pose, the Jacobian column by column, its determinant, the
// analytical Jacobians and the IK formulas. `kinelab derive --format latex` prints them; the
// Derivation panel typesets them beside the arm, and adds the seed report's printouts where the
// report differs (eq. 3.22, fig. 1.16).
#pragma once

#include <string>
#include <vector>

#include "derivation_notation.hpp"

namespace kinelab {

enum class StepKind {
  JointTransform,  ///< A_i, joint i's own transform
  Cumulative,      ///< T_0^i
  Tool,            ///< T, the tool pose
  Definitions,     ///< the named sums (u_1, u_2, ...) the matrix before it uses
  JacobianColumn,  ///< J_i = [z x (p - o); z]
  Jacobian,        ///< J
  Determinant,     ///< det J of the square task block
  Analytical,      ///< a ZYZ or roll-pitch-yaw analytical Jacobian
  Ik,              ///< a closed-form IK formula or one branch's
  ReportNote,      ///< the seed report's own printout, where it differs, with the difference named
};

struct DerivationStep {
  StepKind kind;
  int joint = -1;     ///< the joint the step speaks of (0-based), -1 for the whole arm
  std::string title;  ///< plain text: "A1: joint 1's transform"
  std::string latex;
  std::string note;  ///< plain text under it: the singular set, the report's slip; may be empty
};

/// The steps of `d`, in reading order. A matrix whose entries would run past 60 characters has
/// the sums its entries repeat named u_1, u_2, ... and defined in a Definitions step after it.
std::vector<DerivationStep> derivationSteps(const DerivationParts& parts, const symbolic::Derivation& d);

}  // namespace kinelab
