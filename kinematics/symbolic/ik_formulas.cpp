// The closed-form IK formulas of whichever shape the robot has, or why it has none.
#include "ik_formulas.hpp"

#include <algorithm>
#include <stdexcept>

namespace kinelab::symbolic {

bool isIkSymbol(const std::string& name) {
  static constexpr const char* kNames[] = {"phi",     "c2",     "s2",       "sigma",   "sigma_e", "sigma_s",
                                           "sigma_w", "kappa",  "delta_sq", "alpha_s", "beta_s",  "gamma_s",
                                           "alpha_w", "beta_w", "gamma_w",  "acos"};
  static constexpr const char* kVectors[] = {"p", "w", "u", "z", "t1", "t2", "t", "m", "e1", "e2", "e", "y"};
  if (std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames)) return true;
  if (name.size() == 3 && name[0] == 'r' && name[1] >= '1' && name[1] <= '3' && name[2] >= '1' && name[2] <= '3')
    return true;  // the target's rotation r11 ... r33
  const std::string stem = name.substr(0, name.empty() ? 0 : name.size() - 1);
  return !name.empty() && std::string("xyz").find(name.back()) != std::string::npos &&
         std::find(std::begin(kVectors), std::end(kVectors), stem) != std::end(kVectors);
}

IkFormulas ikFormulas(const Robot& robot, const std::vector<std::string>& joint_names) {
  if (joint_names.size() != static_cast<std::size_t>(robot.dof()))
    throw std::invalid_argument("IK formulas: " + std::to_string(joint_names.size()) + " joint names for " +
                                std::to_string(robot.dof()) + " joints");
  std::string not_scara, no_wrist;
  if (std::optional<IkFormulas> f = detail::scaraIkFormulas(robot, joint_names, &not_scara)) return std::move(*f);
  if (std::optional<IkFormulas> f = detail::wristIkFormulas(robot, joint_names, &no_wrist)) return std::move(*f);
  IkFormulas none;
  none.why_none = "no closed-form IK formulas for " + robot.name() + ": " + not_scara + "; " + no_wrist;
  return none;
}

}  // namespace kinelab::symbolic
