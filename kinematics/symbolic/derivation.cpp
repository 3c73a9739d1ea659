// Deriving a robot: its D-H table (own or derived), the kept names, the product and the Jacobian.
#include "derivation.hpp"

#include "ik_formulas.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "description_conversion.hpp"

namespace kinelab::symbolic {
namespace {

/// Which parameters `request` keeps, by their index in `names`; a kept name that is a joint's
/// variable (the seed SCARA's d3) or not a parameter at all is an error, or, for keep_all, a note
/// in `not_kept`.
std::vector<bool> keptParameters(const Robot& robot, const std::vector<std::string>& names,
                                 const DerivationRequest& request, std::vector<std::string>& not_kept) {
  const std::vector<std::string> joints = robot.jointNames();
  std::vector<bool> kept(names.size(), false);
  auto isJoint = [&](const std::string& name) { return std::find(joints.begin(), joints.end(), name) != joints.end(); };
  for (const std::string& wanted : request.keep) {
    const auto found = std::find(names.begin(), names.end(), wanted);
    if (found == names.end()) {
      std::string list;
      for (const std::string& name : names) list += (list.empty() ? "" : " ") + name;
      throw KeepError("'" + wanted + "' is not one of " + robot.name() + "'s parameters" +
                      (list.empty() ? " (its screws have none)" : " (" + list + ")"));
    }
    if (isJoint(wanted)) throw KeepError("'" + wanted + "' is " + robot.name() + "'s joint variable, a symbol already");
    kept[static_cast<std::size_t>(found - names.begin())] = true;
  }
  if (request.keep_all)
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (isJoint(names[k]))
        not_kept.push_back(names[k] + " (the joint variable's name: its offset stays a number)");
      else
        kept[k] = true;
    }
  return kept;
}

/// The robot in the description to multiply out: itself, or with a D-H table derived.
Derivation describedRobot(const Robot& robot, DescriptionKind kind, const DerivationRequest& request) {
  const bool own_table = robot.dh() && (!request.convention || robot.dh()->convention == *request.convention);
  if (kind != DescriptionKind::DenavitHartenberg || own_table) return Derivation(robot);
  DerivedRobot table = withPrimaryDescription(robot, kind, request.convention.value_or(DhConvention::Standard));
  Derivation out(std::move(table.robot));
  out.derived_table = true;
  out.table_choices = std::move(table.choices);
  return out;
}

}  // namespace

std::string pythonSymbol(const std::string& name) {
  // SymPy's own names that sympify would not read as a plain symbol, and Python's keywords
  static constexpr const char* kTaken[] = {"E", "I", "N", "O", "Q", "S", "pi", "oo", "beta", "gamma", "zeta", "lambda",
                                           "and", "as", "def", "del", "for", "from", "if", "in", "is", "not", "or",
                                           "pass", "while", "with", "yield", "class", "else", "import", "return", "try",
                                           "sin", "cos", "sqrt", "exp", "atan2",
                                           // the derivation's own symbols: Euler angles (the IK's are isIkSymbol's)
                                           "theta", "psi", "roll", "pitch", "yaw"};
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "q_" + out;
  // u1, u2, ... name the text's repeated sums
  const bool sum_name = out.size() > 1 && out[0] == 'u' && std::all_of(out.begin() + 1, out.end(), [](char c) {
                          return std::isdigit(static_cast<unsigned char>(c));
                        });
  if (sum_name || isIkSymbol(out) || std::find(std::begin(kTaken), std::end(kTaken), out) != std::end(kTaken))
    out += '_';
  return out;
}

namespace {

/// A name a typeset formula can carry: one letter, or theta, phi or psi, and at most two digits.
bool isShortName(const std::string& name) {
  const std::size_t digits = std::min(name.find_first_of("0123456789"), name.size());
  const std::string letters = name.substr(0, digits);
  const bool short_letters = letters.size() == 1 || letters == "theta" || letters == "phi" || letters == "psi";
  return short_letters && name.size() - digits <= 2 &&
         name.find_first_not_of("0123456789", digits) == std::string::npos;
}

/// The joints' names as SymPy symbols, each once; numbered (q1, d2, ...) when asked and one is a word.
void nameJoints(Derivation& out, bool numbered) {
  std::vector<std::string>& joints = out.fk.names.joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    joints[j] = pythonSymbol(joints[j]);
    // "joint-1" and "joint_1" both read joint_1: the later one gets its number
    const auto before = joints.begin() + static_cast<long>(j);
    if (std::find(joints.begin(), before, joints[j]) != before) joints[j] += "_" + std::to_string(j + 1);
  }
  if (!numbered || std::all_of(joints.begin(), joints.end(), isShortName)) return;
  // q for every joint, slides too: d_j is a D-H table's offset parameter, which may be kept
  for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = "q" + std::to_string(j + 1);
  out.joints_numbered = true;
}

}  // namespace

Derivation derive(const Robot& robot, const DerivationRequest& request) {
  // a derived table is D-H's, the kind asked for
  const DescriptionKind kind = request.description.value_or(robot.primary());
  Derivation out = describedRobot(robot, kind, request);
  const std::vector<std::string> names = parameterNames(out.robot, kind);
  out.fk = deriveForwardKinematics(out.robot, kind, keptParameters(out.robot, names, request, out.not_kept));
  nameJoints(out, request.numbered_joints);
  out.jacobian = deriveGeometricJacobian(out.robot, out.fk);
  if (request.determinant) out.determinant = squareBlockDeterminant(out.jacobian);
  if (request.analytical) {
    out.zyz = deriveAnalyticalJacobian(out.fk, out.jacobian, EulerConvention::Zyz);
    out.rpy = deriveAnalyticalJacobian(out.fk, out.jacobian, EulerConvention::Rpy);
  }
  if (request.ik) out.ik = ikFormulas(out.robot, out.fk.names.joints);
  return out;
}

}  // namespace kinelab::symbolic
