// Which description to multiply out, and the checks every description shares.
#include "symbolic_chain.hpp"

#include <stdexcept>

namespace kinelab::symbolic {

// One bit per joint names an angle sum (Factor::joints); a Robot has at most kMaxJoints.
static_assert(kMaxJoints <= 64, "symbolic kinematics keeps a joint's angle as one bit of a 64-bit mask");

std::vector<std::string> parameterNames(const Robot& robot, DescriptionKind description) {
  switch (description) {
    case DescriptionKind::DenavitHartenberg:
      if (!robot.dh()) throw std::invalid_argument(robot.name() + " has no D-H table to derive symbolically");
      return dhParameterNames(robot);
    case DescriptionKind::ElementaryTransforms: return etsParameterNames(robot);
    case DescriptionKind::Screws: return {};
  }
  return {};
}

SymbolicForwardKinematics deriveForwardKinematics(const Robot& robot, DescriptionKind description,
                                                  const std::vector<bool>& kept) {
  parameterNames(robot, description);  // the D-H table's presence
  SymbolicForwardKinematics out = description == DescriptionKind::DenavitHartenberg ? deriveDh(robot, kept)
                                  : description == DescriptionKind::Screws          ? deriveScrews(robot)
                                                                                    : deriveEts(robot, kept);
  out.names.joints = robot.jointNames();
  return out;
}

}  // namespace kinelab::symbolic
