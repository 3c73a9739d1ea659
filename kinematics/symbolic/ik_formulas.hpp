// The closed-form inverse kinematics as formulas with the robot's own numbers: for SCARA-shaped
// arms, the seed report's eq. 1.26 as ERRATA 5 corrects it (atan2, both elbows), read off the same
// geometry the numeric solver uses (ScaraGeometry), so the formulas and `kinelab ik` agree.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "formula.hpp"
#include "robot.hpp"

namespace kinelab::symbolic {

struct IkBranchFormulas {
  std::string name;                      ///< "elbow q2 < 0"
  std::pair<std::string, Formula> sine;  ///< the branch's choice, written as a named formula (s2 = -sqrt(1 - c2**2))
  std::vector<Formula> steps;            ///< each joint's value in the named quantities (q4 = phi - q1 - q2)
  std::vector<Formula> q;                ///< each joint's value in the targets alone, for sympify
};

struct IkFormulas {
  std::string solver;  ///< "SCARA (eq. 1.26 with atan2)"; empty when there is no closed form
  std::string why_none;
  std::vector<Formula> targets;                        ///< px py pz phi
  std::vector<std::pair<std::string, Formula>> named;  ///< shared quantities: c2
  std::vector<IkBranchFormulas> branches;
};

/// The formulas for `robot`, its joints named `joint_names` in them, or none with why_none set.
/// Values are the principal ones (atan2's range); the solver also lists their wrappings within the
/// joint limits.
IkFormulas ikFormulas(const Robot& robot, const std::vector<std::string>& joint_names);

}  // namespace kinelab::symbolic
