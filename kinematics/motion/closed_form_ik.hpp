// What a closed-form IK solver answers, whichever arm it solves: every branch it found (those
// within the joint limits first), with a status and a reason the caller must look at.
#pragma once

#include <array>
#include <string>

#include "ik_status.hpp"

namespace kinelab {

template <class Solution>
struct ClosedFormIkResult {
  static constexpr int kCapacity = 8;
  IkStatus status = IkStatus::OutOfReach;
  std::string reason;  ///< empty when solved
  std::array<Solution, kCapacity> solutions;
  int count = 0;           ///< valid entries of `solutions`, those within limits first
  bool truncated = false;  ///< more solutions exist than kCapacity holds (a SCARA's wrapped angles)
};

}  // namespace kinelab
