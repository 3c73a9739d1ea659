// Deriving a robot: its D-H table (own or derived), the kept names, the product and the Jacobian.
#include "derivation.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "description_conversion.hpp"

namespace kinelab::symbolic {
namespace {

/// Row by row, which parameters `request` keeps; a kept name that is a joint's variable (the seed
/// SCARA's d3) or not a parameter at all is an error, or, for keep_all, a note in `not_kept`.
std::vector<KeptParameters> keptParameters(const Robot& robot, const DerivationRequest& request,
                                           std::vector<std::string>& not_kept) {
  const std::vector<std::string> names = parameterNames(robot), joints = robot.jointNames();
  std::vector<KeptParameters> kept(static_cast<std::size_t>(robot.dof()), KeptParameters{});
  auto isJoint = [&](const std::string& name) { return std::find(joints.begin(), joints.end(), name) != joints.end(); };
  for (const std::string& wanted : request.keep) {
    const auto found = std::find(names.begin(), names.end(), wanted);
    if (found == names.end()) {
      std::string list;
      for (const std::string& name : names) list += (list.empty() ? "" : " ") + name;
      throw std::invalid_argument("'" + wanted + "' is not one of " + robot.name() + "'s D-H parameters (" + list +
                                  ")");
    }
    if (isJoint(wanted))
      throw std::invalid_argument("'" + wanted + "' is " + robot.name() + "'s joint variable, a symbol already");
    const std::size_t index = static_cast<std::size_t>(found - names.begin());
    kept[index / 4][index % 4] = true;
  }
  if (request.keep_all)
    for (std::size_t index = 0; index < names.size(); ++index) {
      if (isJoint(names[index])) {
        not_kept.push_back(names[index] + " (the joint variable's name: its offset stays a number)");
        continue;
      }
      kept[index / 4][index % 4] = true;
    }
  return kept;
}

}  // namespace

std::vector<std::string> parameterNames(const Robot& dh_robot) {
  if (!dh_robot.dh()) throw std::invalid_argument(dh_robot.name() + " has no D-H table to name parameters in");
  std::vector<std::string> names;
  for (int j = 0; j < dh_robot.dof(); ++j)
    for (int which = 0; which < 4; ++which) names.push_back(parameterName(dh_robot.dh()->convention, j, which));
  return names;
}

std::string pythonSymbol(const std::string& name) {
  // SymPy's own names that sympify would not read as a plain symbol, and Python's keywords
  static constexpr const char* kTaken[] = {
      "E",     "I",     "N",    "O",      "Q",      "S",   "pi",  "oo",  "beta", "gamma", "zeta", "lambda", "and",
      "as",    "def",   "del",  "for",    "from",   "if",  "in",  "is",  "not",  "or",    "pass", "while",  "with",
      "yield", "class", "else", "import", "return", "try", "sin", "cos", "sqrt", "exp",   "atan2"};
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "q_" + out;
  if (std::find(std::begin(kTaken), std::end(kTaken), out) != std::end(kTaken)) out += '_';
  return out;
}

Derivation derive(const Robot& robot, const DerivationRequest& request) {
  const bool own_table = robot.dh().has_value();
  DerivedRobot table =
      own_table ? DerivedRobot{robot, {}} : withPrimaryDescription(robot, DescriptionKind::DenavitHartenberg);
  Derivation out(std::move(table.robot));
  out.derived_table = !own_table;
  out.table_choices = std::move(table.choices);
  const std::vector<KeptParameters> kept = keptParameters(out.robot, request, out.not_kept);
  out.fk = deriveForwardKinematics(out.robot, kept);
  std::vector<std::string>& joints = out.fk.names.joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    joints[j] = pythonSymbol(joints[j]);
    // "joint-1" and "joint_1" both read joint_1: the later one gets its number
    if (std::find(joints.begin(), joints.begin() + static_cast<long>(j), joints[j]) !=
        joints.begin() + static_cast<long>(j))
      joints[j] += "_" + std::to_string(j + 1);
  }
  out.jacobian = deriveGeometricJacobian(out.robot, out.fk);
  if (request.determinant) out.determinant = squareBlockDeterminant(out.jacobian);
  return out;
}

}  // namespace kinelab::symbolic
