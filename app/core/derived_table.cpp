// Deriving the Robot panel's D-H table for a robot described otherwise.
#include "derived_table.hpp"

#include <stdexcept>

namespace kinelab {

std::optional<DerivedTable> deriveTable(const Robot& robot) {
  if (robot.dh()) return std::nullopt;
  DerivedTable table;
  table.origin = robot.source().starts_with("URDF ")          ? "derived from URDF"
                 : robot.primary() == DescriptionKind::Screws ? "derived from the screw axes"
                                                              : "derived from the elementary transforms";
  for (const auto& [rule, name] : kDhSignRuleNames.entries) {
    DerivedTable::ByRule& by = table.by_rule[kDhSignRuleNames.index(rule)];
    try {
      by.derived = derivedDhRobot(robot, DhConvention::Standard, rule);
      by.difference = largestFkDifference(robot, by.derived->robot);
    } catch (const std::invalid_argument& e) {  // a derived number outside its range (a far common normal)
      by.derived.reset();
      by.error = e.what();
    }
  }
  return table;
}

}  // namespace kinelab
