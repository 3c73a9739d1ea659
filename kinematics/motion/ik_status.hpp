// Outcome of an inverse-kinematics query: a status the caller must look at, never a silent success.
#pragma once

namespace kinelab {

enum class IkStatus {
  Solved,              ///< at least one solution within the joint limits
  OutsideJointLimits,  ///< geometrically reachable, but every solution violates a joint limit
  OutOfReach,          ///< no joint values put the tool there (too far, too close, wrong orientation)
  NotConverged,        ///< the numerical solver hit its iteration cap above the tolerance
  NotApplicable,       ///< the solver does not handle this robot (e.g. closed form on a non-SCARA)
};

inline const char* ikStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::OutsideJointLimits: return "outside joint limits";
    case IkStatus::OutOfReach: return "out of reach";
    case IkStatus::NotConverged: return "not converged";
    case IkStatus::NotApplicable: return "not applicable";
  }
  return "?";
}

}  // namespace kinelab
