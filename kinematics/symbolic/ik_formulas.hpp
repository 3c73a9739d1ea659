// The closed-form inverse kinematics as formulas with the robot's own numbers, read off the same
// geometry the numeric solvers use, so that the formulas and `kinelab ik` agree:
// - SCARA-shaped arms: the seed report's eq. 1.26 as ERRATA 5 corrects it (atan2, both elbows);
// - six-joint arms with a spherical wrist (Pieper's case): the wrist centre, then the
//   Paden-Kahan subproblems, joint 3 from the wrist centre's distance to the shoulder, joints 1
//   and 2 turning the wrist centre into place, joints 4 and 5 turning axis 6, and joint 6.
// Each branch is a choice of signs (sigma = +-1) in the same formulas.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formula.hpp"
#include "robot.hpp"

namespace kinelab::symbolic {

/// name = value; `name` is a SymPy symbol ("xw", "q3") and `latex` its LaTeX ("x_{w}").
struct IkDefinition {
  std::string name, latex;
  Formula value;
};

/// One part of the solution ("joint 3: subproblem 3"), its definitions in evaluation order; each
/// uses the targets, the branch's signs, and what earlier definitions named.
struct IkStage {
  std::string title;
  std::vector<IkDefinition> definitions;
  std::string note;  ///< plain text: where the stage's formulas are undefined; may be empty
};

struct IkBranchFormulas {
  std::string name;                 ///< "elbow q2 < 0"; "elbow -, shoulder +, wrist +" for sigma_e = -1, ...
  std::string latex_name;           ///< the name in LaTeX: "\\text{elbow } q_{2} < 0"
  std::vector<IkDefinition> signs;  ///< sigma = -1: evaluated before the stages
  std::vector<Formula> q;           ///< each joint's value: in the targets alone when `q_in_targets`
};

struct IkFormulas {
  std::string solver;  ///< "SCARA (eq. 1.26 with atan2)"; empty when there is no closed form
  std::string why_none;
  std::vector<Formula> targets;  ///< px py pz phi, or px py pz r11 r12 ... r33
  std::vector<IkStage> stages;
  std::vector<IkBranchFormulas> branches;
  /// true when each branch's q is written in the targets alone (SCARA); otherwise q is each joint's
  /// definition in the stages, and evaluating the signs and the stages in order gives it.
  bool q_in_targets = false;
};

/// The formulas for `robot`, its joints named `joint_names` in them, or none with why_none set.
/// Values are the principal ones (atan2's and acos's ranges); the solvers also move revolute joints
/// by whole turns into their limits.
IkFormulas ikFormulas(const Robot& robot, const std::vector<std::string>& joint_names);

/// Whether the formulas use `name` for a target, a sign or a named quantity (r11, kappa, sigma_e,
/// t1x, ...), so that a joint must not be called so.
bool isIkSymbol(const std::string& name);

namespace detail {
/// Each: the formulas, or nothing with `why` set when the robot is not of that shape.
std::optional<IkFormulas> scaraIkFormulas(const Robot& robot, const std::vector<std::string>& joint_names,
                                          std::string* why);
std::optional<IkFormulas> wristIkFormulas(const Robot& robot, const std::vector<std::string>& joint_names,
                                          std::string* why);
}  // namespace detail

}  // namespace kinelab::symbolic
