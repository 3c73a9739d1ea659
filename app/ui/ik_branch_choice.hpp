// Which closed-form IK branch the Cartesian jog shows: never one outside the joint limits unless
// the user asked for it by name.
#pragma once

#include <optional>

#include "scara_ik.hpp"

namespace kinelab {

/// The branch to show for a target: `chosen` when it is within the limits, or outside them and
/// asked for `anyway`; else the first within the limits; none when every branch breaks a limit
/// and none was asked for (the arm then stays where it is).
inline std::optional<int> branchToShow(const ScaraIkResult& ik, int chosen, bool anyway) {
  if (chosen >= 0 && chosen < ik.count && (anyway || ik.solutions[chosen].within_limits)) return chosen;
  for (int k = 0; k < ik.count; ++k)
    if (ik.solutions[k].within_limits) return k;
  return std::nullopt;
}

}  // namespace kinelab
