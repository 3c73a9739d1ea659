// Outcome of an inverse-kinematics query: a status the caller must look at, never a silent success.
#pragma once

#include <string>

#include "joint.hpp"
#include "name_table.hpp"

namespace kinelab {

enum class IkStatus {
  Solved,              ///< at least one solution within the joint limits
  OutsideJointLimits,  ///< geometrically reachable, but every solution violates a joint limit
  OutOfReach,          ///< no joint values put the tool there (too far, too close, wrong orientation)
  NotConverged,        ///< the numerical solver hit its iteration cap above the tolerance
  NotApplicable,       ///< the solver does not handle this robot (e.g. closed form on a non-SCARA)
};

inline constexpr NameTable<IkStatus, 5> kIkStatusNames{{{{IkStatus::Solved, "solved"},
                                                         {IkStatus::OutsideJointLimits, "outside joint limits"},
                                                         {IkStatus::OutOfReach, "out of reach"},
                                                         {IkStatus::NotConverged, "not converged"},
                                                         {IkStatus::NotApplicable, "not applicable"}}}};
inline const char* ikStatusName(IkStatus status) { return kIkStatusNames.name(status); }

/// "q2 = 230 deg outside [-45, 225] deg" (revolute, shown in degrees) or "d3 = 0.2 m outside
/// [0.3048, 1.27] m", for the reasons IK solvers give.
std::string limitBreachText(const Joint& joint, double value);

}  // namespace kinelab
