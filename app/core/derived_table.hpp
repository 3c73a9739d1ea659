// The D-H table the Robot panel shows beside the elementary transforms of a robot that has none
// (a URDF, an ETS or a screw description): derived by common normals, with the free choices made
// and the largest FK difference from the robot itself, so that a class sees how close it is.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "description_conversion.hpp"
#include "fk_comparison.hpp"
#include "robot.hpp"

namespace kinelab {

struct DerivedTable {
  /// The table by one sign rule (a >= 0, or zero theta offsets as datasheets have it).
  struct ByRule {
    std::optional<DerivedRobot> derived;  ///< none when the derivation failed (`error` says why)
    FkDifference difference;
    std::string error;
  };
  std::array<ByRule, kDhSignRuleNames.size()> by_rule;  ///< in kDhSignRuleNames' order
  const ByRule& operator[](DhSignRule rule) const { return by_rule[kDhSignRuleNames.index(rule)]; }
  /// "derived from URDF" (or from the elementary transforms, the screw axes).
  std::string origin;
};

/// The table for `robot` (standard convention) by each sign rule, or none for a robot with a
/// table of its own. Each derivation and its 1000 FK comparisons take about a millisecond: part
/// of the results, off the frame.
std::optional<DerivedTable> deriveTable(const Robot& robot);

}  // namespace kinelab
